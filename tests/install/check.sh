#!/usr/bin/env bash
# The installed suite without its sources: builds a copy of the source tree (the installed
# targets only: no tests, examples, Python module or renderer), installs it into a prefix, deletes the copy and its build folder, then
#   1. runs the installed collide --scenario I and compares its result files with those of
#      the reference build's collide (same bytes except manifest.json's time/host and the
#      lines of report.md/html that name the run: git commit, experiment path, command),
#   2. checks that collide --render of this build says the renderer is not built (exit 2),
#   3. builds tests/install/consumer against the installed CMake package
#      (find_package(mrm_suite), mrms::metrics, mrms::robot) and compares its numbers with
#      the installed mrm tool's.
# Usage: tests/install/check.sh [REFERENCE_BIN_DIR]   (default: build/bin)
# Extra configure arguments for the copy: MRMS_CMAKE_ARGS.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
ref_bin=$(cd "${1:-$src/build/bin}" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/mrms-install-check.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install check: FAIL: $*" >&2; exit 1; }

# a copy of the sources without build folders or results, built and installed
mkdir "$work/src"
tar -C "$src" --exclude='./build*' --exclude=./results --exclude=./.git -cf - . | tar -C "$work/src" -xf -
# only what is installed: the tools and the libraries they link (the Python module is
# installed and imported by the main build's python_installed_import test)
cmake -S "$work/src" -B "$work/src/build" -DCMAKE_BUILD_TYPE=Release -DMRMS_BUILD_TESTS=OFF \
  -DMRMS_BUILD_EXAMPLES=OFF -DMRMS_WITH_RENDERING=OFF -DMRMS_BUILD_PYTHON=OFF ${MRMS_CMAKE_ARGS:-} >/dev/null
cmake --build "$work/src/build" -j"$(nproc)" --target mrm collide cube motion >/dev/null
cmake --install "$work/src/build" --prefix "$prefix" >/dev/null
rm -rf "$work/src"
[ ! -e "$work/src" ] || fail "the source copy is still there"
# the installed data, headers and CMake package do not name the deleted tree (the binaries
# do, in MRMS_CHECK's file names, which is not a path the tools read data from)
for d in share include lib/cmake; do
  if grep -rlF "$work/src" "$prefix/$d" >/dev/null; then fail "installed files name the source tree: $(grep -rlF "$work/src" "$prefix/$d")"; fi
done

# 1. the installed tool finds its data in PREFIX/share/mrm_suite and computes what the
#    reference build computes (MRMS_DATA_DIR unset so that only the share folder can work)
(cd "$work" && env -u MRMS_DATA_DIR "$prefix/bin/collide" --scenario I --out "$work/r" >/dev/null) \
  || fail "installed collide --scenario I failed"
(cd "$work" && env -u MRMS_DATA_DIR "$ref_bin/collide" --scenario I --out "$work/ref" >/dev/null) \
  || fail "reference collide --scenario I failed"
compared=0
while IFS= read -r f; do
  case "$f" in manifest.json|report.md|report.html) continue ;; esac
  cmp -s "$work/ref/$f" "$work/r/$f" || fail "result file $f differs from the reference build's"
  compared=$((compared + 1))
done < <(cd "$work/ref" && find . -type f | sed 's|^\./||' | sort)
[ "$(cd "$work/ref" && find . -type f | sort)" = "$(cd "$work/r" && find . -type f | sort)" ] \
  || fail "the installed collide wrote other files than the reference"
[ "$compared" -ge 3 ] || fail "only $compared result files compared"
# report.md differs only where it names the run: the version line (git commit), the
# experiment and map files' paths and the command line
strip() { grep -v -e '^Suite ' -e '^| experiment file |' -e '^| map file |' -e '/bin/collide ' "$1"; }
diff <(strip "$work/ref/report.md") <(strip "$work/r/report.md") >&2 \
  || fail "report.md differs beyond the lines that name the run"

# 2. no renderer in this build: --render is refused before any work
set +e
err=$(cd "$work" && "$prefix/bin/collide" --scenario I --render --out "$work/r-render" 2>&1 >/dev/null)
status=$?
set -e
[ "$status" -eq 2 ] || fail "collide --render without renderer: expected exit 2, got $status: $err"
[[ "$err" == *MRMS_WITH_RENDERING* ]] || fail "collide --render without renderer: message does not name MRMS_WITH_RENDERING: $err"
[ ! -e "$work/r-render" ] || fail "collide --render without renderer wrote $work/r-render"

# 3. another project builds against the installed package
cmake -S "$src/tests/install/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/consumer" >/dev/null
read -r mrm_kg vmax_mps < <("$work/consumer/consumer")
json=$(env -u MRMS_DATA_DIR "$prefix/bin/mrm" --posture q_min --point tcp --region chest --json)
tool_mrm=$(printf '%s' "$json" | tr -d ' \n' | sed -E 's/.*"mrm_kg":([^,}]*).*/\1/')
tool_vmax=$(printf '%s' "$json" | tr -d ' \n' | sed -E 's/.*"transient_speed_limit_mps":([^,}]*).*/\1/')
# the same library on the same model and point: equal to the last bit (awk compares numbers)
awk -v a="$mrm_kg" -v b="$tool_mrm" 'BEGIN { exit !(a + 0 == b + 0) }' \
  || fail "consumer MRM $mrm_kg kg differs from mrm's $tool_mrm kg"
awk -v a="$vmax_mps" -v b="$tool_vmax" 'BEGIN { exit !(a + 0 == b + 0) }' \
  || fail "consumer v_max $vmax_mps m/s differs from mrm's $tool_vmax m/s"
echo "install check: ok ($compared result files equal, consumer MRM $mrm_kg kg, v_max $vmax_mps m/s)"
