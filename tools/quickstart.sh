#!/usr/bin/env bash
# README command 1: install what is missing, build Release, render the built-in showcase headless to showcase.png.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target facet
# Three frames: the first compiles shaders and uploads meshes; the others give steady-state CPU and GPU times.
build/release/runtime/facet render showcase -o showcase.png --headless --frames 3 "$@"
