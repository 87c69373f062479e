# Runtime options of the sanitizer build (build-asan, -DMRMS_SANITIZE=address,undefined).
# Source it before building or running that build's tests:
#   source tests/sanitizers/env.sh && ctest --test-dir build-asan -j2
# Exit codes of their own, so that a sanitizer report in a tool a test runs as a
# subprocess never passes for the tool's own exit status (1 internal, 2 input, 3 MuJoCo).
_mrms_san_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export ASAN_OPTIONS="exitcode=86:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="exitcode=87:print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="exitcode=88:suppressions=${_mrms_san_dir}/lsan.supp"
unset _mrms_san_dir
