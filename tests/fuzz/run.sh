#!/usr/bin/env bash
# Builds and runs one libFuzzer target for a given time:
#   tests/fuzz/run.sh TARGET SECONDS [libFuzzer options...]
# TARGET: experiment_config | cube_config | urdf_to_mjcf | cube_merge | mjcf_robot | trajectory.
# Builds into build-fuzz/ (clang, -DMRMS_BUILD_FUZZERS=ON), starts from the committed seeds
# (tests/fuzz/corpus/TARGET, read only) and a working corpus build-fuzz/fuzz/corpus-TARGET
# that grows across runs. Runs in fork mode and goes on after a crash, so one known bug
# does not hide the others; every crashing input lands in build-fuzz/fuzz/artifacts-TARGET/
# (crash-*, timeout-*, oom-*, leak-*). Prints libFuzzer's stat lines and, at the end, the
# list of artifacts. Exit status 0 if the run found nothing, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/../.."
targets="experiment_config cube_config urdf_to_mjcf cube_merge mjcf_robot trajectory"
if [ $# -lt 2 ] || [[ " $targets " != *" $1 "* ]] || ! [[ "$2" =~ ^[0-9]+$ ]]; then
  echo "usage: tests/fuzz/run.sh TARGET SECONDS [libFuzzer options...]; TARGET: $targets" >&2
  exit 2
fi
target=$1 seconds=$2
shift 2
build=${MRMS_FUZZ_BUILD_DIR:-build-fuzz}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DMRMS_BUILD_TESTS=OFF -DMRMS_BUILD_FUZZERS=ON "${launcher[@]}" >/dev/null
fi
# MRMS_FUZZ_NO_BUILD=1: run the binary as built (e.g. while another build uses the tree)
[ -n "${MRMS_FUZZ_NO_BUILD:-}" ] || cmake --build "$build" -j"${MRMS_FUZZ_BUILD_JOBS:-2}" --target "fuzz_$target" >/dev/null
work="$build/fuzz"
corpus="$work/corpus-$target" artifacts="$work/artifacts-$target"
mkdir -p "$corpus" "$artifacts"
dict=()
[ -f "tests/fuzz/dict/$target.dict" ] && dict=(-dict="tests/fuzz/dict/$target.dict")
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
"$work/fuzz_$target" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "${dict[@]}" "$@" "$corpus" "tests/fuzz/corpus/$target" || status=$?
found=$(find "$artifacts" -type f | sort)
if [ -n "$found" ]; then
  echo "run.sh: $target: $(echo "$found" | wc -l) artifact(s):"
  echo "$found"
  exit 1
fi
echo "run.sh: $target: no findings in ${seconds} s"
exit "$status"
