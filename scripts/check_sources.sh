#!/usr/bin/env bash
# Source checks CI runs: every C++ file formatted by the project's .clang-format, no include
# cycle between folders (a folder depends on another when one of its files includes
# <manipopt/that/folder/...>), and none between the library's components (a .h/.cc pair is one
# component; it depends on another when either file includes the other's header), and no
# function over 120 lines outside the tests (scripts/check_function_length.py).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mapfile -t sources < <(git ls-files '*.h' '*.cc')

echo "-- clang-format: ${#sources[@]} files"
clang-format --dry-run -Werror "${sources[@]}"

echo "-- include graph between folders"
edges=$(for file in "${sources[@]}"; do
  from=$(dirname "$file")
  grep -oE '^#include <manipopt/[a-z_/]+/' "$file" | sed -E 's@#include <manipopt/@@; s@/$@@' |
    while read -r to; do [ "$to" != "$from" ] && echo "$from $to"; done
done | sort -u)
echo "$edges" | sed 's/ / -> /; s/^/   /'
if ! echo "$edges" | tsort >/dev/null 2>"$root/.tsort.err"; then
  cat "$root/.tsort.err" >&2
  rm -f "$root/.tsort.err"
  echo "include cycle between folders (tsort lists the loop above)" >&2
  exit 1
fi
rm -f "$root/.tsort.err"

echo "-- include graph between components"
mapfile -t library < <(git ls-files 'core/*' 'kinematics/*' 'factors/*' 'solver/*' | grep -E '\.(h|cc)$')
components=$(for file in "${library[@]}"; do
  from="${file%.*}"
  grep -oE '^#include <manipopt/[a-z_/]+\.h>' "$file" | sed -E 's@#include <manipopt/@@; s@\.h>$@@' |
    while read -r to; do [ "$to" != "$from" ] && echo "$from $to"; done
done | sort -u)
if ! echo "$components" | tsort >/dev/null 2>"$root/.tsort.err"; then
  cat "$root/.tsort.err" >&2
  rm -f "$root/.tsort.err"
  echo "include cycle between components (tsort lists the loop above)" >&2
  exit 1
fi
rm -f "$root/.tsort.err"

echo "-- function lengths"
python3 "$root/scripts/check_function_length.py"
echo "-- sources ok"
