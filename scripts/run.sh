#!/usr/bin/env bash
# The main job: set up, build, and show the result. For now: the UR10 at a near-singular and at
# a dexterous configuration, side by side.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" >/dev/null
"$root/build/bin/manipopt" inspect --robot "$root/configs/robots/ur10.urdf" \
  --q-file "$root/configs/poses/ur10_near_singular_and_dexterous.txt"
