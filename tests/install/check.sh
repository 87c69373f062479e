#!/usr/bin/env bash
# The installed suite without its sources: installs a build tree (nothing is built again:
# the install rules copy what the build made) into a prefix, then, with the source tree
# hidden (a private mount namespace binds an empty folder over it, so that no installed
# file can reach it),
#   1. runs the installed collide --scenario I and compares its result files with those of
#      the build's own collide (same bytes except manifest.json's time/host and the lines
#      of report.md/html that name the run: git commit, experiment path, command),
#   2. checks that the installed data, headers and CMake package do not name the source tree,
#   3. builds tests/install/consumer against the installed CMake package
#      (find_package(mrm_suite), mrms::metrics, mrms::robot) and compares its numbers with
#      the installed mrm tool's.
# Usage: tests/install/check.sh [BUILD_DIR]   (default: build; BUILD_DIR/bin also accepted)
# A build configured with -DMRMS_WITH_RENDERING=OFF is checked the same way, and then also
#   4. collide --render refuses (exit 2, naming MRMS_WITH_RENDERING) and writes nothing.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build}
[ "$(basename "$build")" = bin ] && build=$(dirname "$build")
build=$(cd "$build" && pwd)
ref_bin=$build/bin
work=$(mktemp -d "${TMPDIR:-/tmp}/mrms-install-check.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install check: FAIL: $*" >&2; exit 1; }
[ -x "$ref_bin/collide" ] && [ -x "$ref_bin/mrm" ] || fail "no built tools in $ref_bin (build first)"

cmake --install "$build" --prefix "$prefix" >/dev/null
cp -r "$src/tests/install/consumer" "$work/consumer-src"

# Runs a command with the source tree out of reach: in a private mount namespace (root, or
# an unprivileged user namespace) an empty folder is bound over it. Where neither can be
# made, the command runs with the sources present and a note says so.
mkdir "$work/empty"
hidden_note=""
without_sources() {
  if unshare -m true 2>/dev/null; then
    unshare -m sh -c 'mount --bind "$0" "$1" && shift && exec "$@"' "$work/empty" "$src" "$@"
  elif unshare -rm true 2>/dev/null; then
    unshare -rm sh -c 'mount --bind "$0" "$1" && shift && exec "$@"' "$work/empty" "$src" "$@"
  else
    hidden_note=" (note: no mount namespace here: the sources could not be hidden)"
    "$@"
  fi
}
# the namespace really hides them
if [ -z "$hidden_note" ] && unshare -m true 2>/dev/null; then
  [ -z "$(without_sources ls -A "$src")" ] || fail "the source tree is still visible in the namespace"
fi

# the installed data, headers and CMake package do not name the source or build tree (the
# binaries do, in MRMS_CHECK's file names, which is not a path the tools read data from)
for d in share include lib/cmake; do
  for t in "$src" "$build"; do
    if grep -rlF "$t/" "$prefix/$d" >/dev/null; then fail "installed files name $t: $(grep -rlF "$t/" "$prefix/$d")"; fi
  done
done

# 1. the installed tool finds its data in PREFIX/share/mrm_suite and computes what the
#    reference build computes (MRMS_DATA_DIR unset so that only the share folder can work)
(cd "$work" && without_sources env -u MRMS_DATA_DIR "$prefix/bin/collide" --scenario I --out "$work/r" >/dev/null) \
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

# 4. (a build without renderer) --render is refused before any work
if ! grep -q '^MRMS_WITH_RENDERING:BOOL=ON' "$build/CMakeCache.txt"; then
  set +e
  err=$(cd "$work" && without_sources "$prefix/bin/collide" --scenario I --render --out "$work/r-render" 2>&1 >/dev/null)
  status=$?
  set -e
  [ "$status" -eq 2 ] || fail "collide --render without renderer: expected exit 2, got $status: $err"
  [[ "$err" == *MRMS_WITH_RENDERING* ]] || fail "collide --render without renderer: message does not name MRMS_WITH_RENDERING: $err"
  [ ! -e "$work/r-render" ] || fail "collide --render without renderer wrote $work/r-render"
fi

# 3. another project builds against the installed package
without_sources cmake -S "$work/consumer-src" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
without_sources cmake --build "$work/consumer" >/dev/null
read -r mrm_kg vmax_mps < <(without_sources "$work/consumer/consumer")
json=$(without_sources env -u MRMS_DATA_DIR "$prefix/bin/mrm" --posture q_min --point tcp --region chest --json)
tool_mrm=$(printf '%s' "$json" | tr -d ' \n' | sed -E 's/.*"mrm_kg":([^,}]*).*/\1/')
tool_vmax=$(printf '%s' "$json" | tr -d ' \n' | sed -E 's/.*"transient_speed_limit_mps":([^,}]*).*/\1/')
# the same library on the same model and point: equal to the last bit (awk compares numbers)
awk -v a="$mrm_kg" -v b="$tool_mrm" 'BEGIN { exit !(a + 0 == b + 0) }' \
  || fail "consumer MRM $mrm_kg kg differs from mrm's $tool_mrm kg"
awk -v a="$vmax_mps" -v b="$tool_vmax" 'BEGIN { exit !(a + 0 == b + 0) }' \
  || fail "consumer v_max $vmax_mps m/s differs from mrm's $tool_vmax m/s"
echo "install check: ok ($compared result files equal, consumer MRM $mrm_kg kg, v_max $vmax_mps m/s)$hidden_note"
