#!/usr/bin/env bash
# Plays the sample game to its win, headless, with its input script, and checks what a player would: the
# outcome line (every gem, both pulses: each tap of Space seen once by the fixed step) and the last frame
# against tests/golden/examples/lantern_win_320x180.png.
#   play-lantern.sh LANTERN FACET COMPARE OUT_DIR GOLDEN_JSON
# Exit status 77 (ctest: skipped) when the GL driver is not the golden's.
set -euo pipefail
lantern=$1 facet=$2 compare=$3 out=$4 golden=$5
mkdir -p "$out"
data="$(dirname "$lantern")/lantern-data"
output=$("$lantern" --headless --size 320x180 --script "$data/win.json" --capture "$out/lantern_win_320x180.png")
echo "$output"
if ! grep -qE '^lantern: won in [0-9.]+ s with 5/5 gems and 2 pulses' <<<"$output"; then
  echo "play-lantern: the scripted run did not win with 5/5 gems and 2 pulses" >&2
  exit 1
fi
FACET_GL_RENDERER=$("$facet" info --headless | sed -n 's/^renderer: *//p')
export FACET_GL_RENDERER
exec "$compare" "$out/lantern_win_320x180.png" "$golden"
