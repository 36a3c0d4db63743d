#!/usr/bin/env bash
# docs/game.md quotes examples/hello/ verbatim: every code block that follows a `<!-- examples/PATH -->` line
# must equal that file, so the guide's code is the code the tests build and run.
#   docs-quote-examples.sh SOURCE_DIR
set -euo pipefail
root=$1
doc="$root/docs/game.md"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Writes each quoted block to $work/N with the quoted path in $work/N.path.
awk -v out="$work" '
  /^<!-- examples\/.* -->$/ { path = $2; n++; print path > (out "/" n ".path"); close(out "/" n ".path"); want = 1; next }
  want && /^```/ { inside = 1; want = 0; next }
  inside && /^```$/ { inside = 0; close(out "/" n); next }
  inside { print > (out "/" n) }
' "$doc"
count=0
for p in "$work"/*.path; do
  [ -e "$p" ] || break
  quoted=$(cat "$p")
  block="${p%.path}"
  if ! diff -u "$root/$quoted" "$block"; then
    echo "docs/game.md: the block quoting $quoted differs from the file (diff above: file, then the doc)" >&2
    exit 1
  fi
  count=$((count + 1))
done
[ "$count" -ge 3 ] || { echo "docs/game.md: expected at least 3 quoted example files, found $count" >&2; exit 1; }
echo "docs/game.md quotes $count example files verbatim"
