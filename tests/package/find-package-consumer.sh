#!/usr/bin/env bash
# A game project's view of Facet: install the build to a temporary prefix, configure and build examples/ as a
# separate CMake project with find_package(Facet CONFIG REQUIRED) against that prefix alone, then play the
# sample game to its win and compare its last frame with the golden.
#   find-package-consumer.sh BUILD_DIR WORK_DIR SOURCE_DIR COMPARE
set -euo pipefail
build=$1 work=$2 source=$3 compare=$4
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
# The package must carry everything: no path into the build or source tree may appear in it.
if grep -rlF -e "$build" -e "$source/" "$work/prefix/lib/cmake/Facet"; then
  echo "find-package-consumer: the installed package refers to the build or source tree (files above)" >&2
  exit 1
fi
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$source/examples" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" "${launcher[@]}" >"$work/configure.log"
cmake --build "$work/build"
exec "$source/tests/package/play-lantern.sh" "$work/build/lantern/lantern" "$work/prefix/bin/facet" "$compare" \
  "$work/out" "$source/tests/golden/examples/lantern_win_320x180.json"
