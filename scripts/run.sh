#!/usr/bin/env bash
# The main job: set up, build, solve the default scenario (the paper's Fig. 3 on the UR10) and
# show the result: the summary on stdout, the files in out/fig3/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" manipopt_cli >/dev/null  # the program only, no tests
"$root/build/bin/manipopt" solve "$root/configs/scenarios/fig3_goal_config.yaml" \
  --out "$root/out/fig3" "$@"
