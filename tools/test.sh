#!/usr/bin/env bash
# README command 2: install what is missing, build everything (GL debug checks on), run the whole suite with ctest.
#   tools/test.sh [--preset NAME] [ctest options...]   another configure/build/test preset (tools/test-sanitizers.sh: asan)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
preset=ci
if [ "${1:-}" = "--preset" ]; then preset=$2; shift 2; fi
tools/install-deps.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset" "$@"
