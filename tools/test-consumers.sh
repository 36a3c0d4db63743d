#!/usr/bin/env bash
# Facet as a game project uses it, beyond what ctest covers (package.find_package installs the ci build and
# builds examples/ with find_package): here examples/ is built in a project that adds Facet with
# add_subdirectory, at CMake's default Release flags (-O3, not Facet's -O2), with Facet's warnings as errors and
# shared libraries, so the code is proved warning-clean at -O3 and the shared-library option is built and run.
# The sample game is then played to its win and its last frame compared with the golden. Runs after
# tools/test.sh (it uses build/ci's facet and facet_golden_compare); .ci/run runs it.
#   tools/test-consumers.sh [BUILD_DIR]      default build/consumer-subdirectory
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build/consumer-subdirectory}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root/tests/package/subdirectory" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DFACET_SOURCE_DIR="$root" -DFACET_WERROR=ON -DFACET_SHARED_LIBS=ON "${launcher[@]}" >/dev/null
grep -q -- '-O3' "$build/CMakeCache.txt" || { echo "test-consumers: expected CMake's -O3 Release flags" >&2; exit 1; }
cmake --build "$build"
"$root/tests/package/play-lantern.sh" "$build/examples/lantern/lantern" "$root/build/ci/runtime/facet" \
  "$root/build/ci/tests/facet_golden_compare" "$build/out" "$root/tests/golden/examples/lantern_win_320x180.json"
"$build/examples/hello/hello" "$root/examples/hello/scene.json" --headless --frames 30 | grep -qx 'hello: 30 frames'
echo "test-consumers: add_subdirectory at -O3 with shared libraries: built warning-clean, Lantern won, hello ran"
