#!/usr/bin/env bash
# Regenerates the key table of docs/config.md from the config schema (solver/spec/spec_fields.cc)
# with `manipopt keys`; the test ConfigSchemaTest.DocsTableIsGenerated fails until this is run
# after a schema change. Needs a built build/bin/manipopt (bash scripts/build.sh manipopt_cli).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
docs="$root/docs/config.md"
table=$(mktemp)
"${MANIPOPT_BUILD_DIR:-$root/build}/bin/manipopt" keys > "$table"
# Replace the block of table lines that starts at the header row.
awk -v table="$table" '
  /^\| key \| default \| meaning \|$/ { while ((getline line < table) > 0) print line; skipping = 1; next }
  skipping && /^\|/ { next }
  { skipping = 0; print }
' "$docs" > "$docs.tmp"
mv "$docs.tmp" "$docs"
rm -f "$table"
echo "updated $docs"
