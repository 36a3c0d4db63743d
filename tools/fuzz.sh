#!/usr/bin/env bash
# Coverage-guided fuzzing of Facet's file readers with libFuzzer (clang-14, libfuzzer-14-dev; the targets and
# their seed corpora are listed in tests/fuzz/targets.txt).
#
#   tools/fuzz.sh TARGET SECONDS [libFuzzer options...]   fuzz one target, e.g. tools/fuzz.sh gltf 600
#   tools/fuzz.sh --all SECONDS                           every target in turn, SECONDS each (CI: 20)
#   tools/fuzz.sh --list                                  the targets
#
# The build is build/fuzz (clang, AddressSanitizer + UndefinedBehaviorSanitizer + libFuzzer's coverage; only
# core, ecs and content, which hold every reader). Each target keeps the inputs that found new coverage in
# build/fuzz/corpus/TARGET, next to its read-only seeds. A crash, leak, hang (10 s) or sanitizer report stops
# the run, leaves the input in build/fuzz/crashes/TARGET/ and exits non-zero: fix it, then copy the input to
# tests/fuzz/regressions/TARGET/, where ctest replays it (fuzz.replay.TARGET) in every build from then on.
#
# What the fuzzer sees: Facet's code and tinygltf (a header, compiled into Facet) are instrumented, so coverage
# guides the fuzzer through them and the sanitizers check every access they make. OpenImageIO, OpenMesh, libpng,
# libjpeg, OpenEXR and the C library are Debian's uninstrumented builds: their inside gives no coverage and
# their memory errors are caught only where they pass through intercepted functions (malloc, memcpy, ...), and
# the image and mesh targets mostly explore what Facet does with what those libraries return.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/fuzz"
targets_file="$root/tests/fuzz/targets.txt"

die() { echo "fuzz: $*" >&2; exit 2; }
targets() { grep -E '^[a-z]' "$targets_file" | awk '{print $1}'; }

[ $# -ge 1 ] || die "usage: tools/fuzz.sh TARGET SECONDS [options] | --all SECONDS | --list"
if [ "$1" = "--list" ]; then targets; exit 0; fi
command -v clang++-14 >/dev/null || die "needs clang-14 and libfuzzer-14-dev (tools/install-deps.sh installs them)"

configure() {
  [ -f "$build/build.ninja" ] && return 0
  # libstdc++ 12's <expected> needs clang 16; tests/fuzz/compat holds a stand-in for this build (see its header).
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACET_FUZZ=ON \
    -DFACET_BUILD_TESTS=OFF -DFACET_BUILD_EDITOR=OFF -DFACET_WERROR=OFF \
    -DCMAKE_CXX_FLAGS="-isystem $root/tests/fuzz/compat -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
    >/dev/null
}

# fuzz TARGET SECONDS [options]: one libFuzzer run; its exit status.
fuzz() {
  local target=$1 seconds=$2; shift 2
  local line
  line=$(grep -E "^$target[[:space:]]" "$targets_file") || die "unknown target '$target' (tools/fuzz.sh --list)"
  local seeds=()
  for dir in $(echo "$line" | awk '{for (i = 4; i <= NF; ++i) print $i}'); do seeds+=("$root/$dir"); done
  [ -d "$root/tests/fuzz/regressions/$target" ] && seeds+=("$root/tests/fuzz/regressions/$target")
  cmake --build "$build" --target "facet_fuzz_$target" >/dev/null
  mkdir -p "$build/corpus/$target" "$build/crashes/$target"
  echo "fuzz: $target for $seconds s (corpus build/fuzz/corpus/$target, seeds ${seeds[*]#$root/})"
  # Leaks are reported, but for those tests/lsan.supp names (inside Debian's libraries; for the image
  # targets the full unwind lets the suppressions see those frames, at a quarter of the speed). The malloc limit
  # sits just above Facet's own largest allocation (kMaxDecodedImageBytes, 2 GiB): anything larger is a limit
  # Facet failed to enforce.
  local unwind=""
  case "$target" in image_*) unwind="fast_unwind_on_malloc=0:" ;; esac
  ASAN_OPTIONS="detect_leaks=1:$unwind${ASAN_OPTIONS:-}" LSAN_OPTIONS="suppressions=$root/tests/lsan.supp" \
  UBSAN_OPTIONS="print_stacktrace=1:${UBSAN_OPTIONS:-}" \
    "$build/tests/fuzz/facet_fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=6144 -malloc_limit_mb=2100 \
    -print_final_stats=1 -artifact_prefix="$build/crashes/$target/" "$@" "$build/corpus/$target" "${seeds[@]}"
}

configure
if [ "$1" = "--all" ]; then
  [ $# -ge 2 ] || die "usage: tools/fuzz.sh --all SECONDS"
  status=0
  # A fixed seed: the same corpus and time give the same run (CI starts from the seeds alone).
  for t in $(targets); do fuzz "$t" "$2" -seed=1 >"$build/$t.log" 2>&1 || { status=1; echo "fuzz: $t FAILED:"; tail -n 40 "$build/$t.log"; }
    grep -E "stat::number_of_executed_units|cov: " "$build/$t.log" | tail -n 2 | sed "s/^/fuzz: $t: /"
  done
  exit $status
fi
[ $# -ge 2 ] || die "usage: tools/fuzz.sh TARGET SECONDS [options]"
fuzz "$@"
