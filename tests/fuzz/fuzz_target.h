#pragma once
// What every fuzz target shares: one input is one call of `fuzz_one` (a function each
// target defines). A thrown mrms::InputError is a correct outcome (the input was rejected
// with a message); any other exception is a finding, and so is a signal, a sanitizer report
// or an MRMS_CHECK abort (those end the process on their own).
//
// The same target source is compiled twice: with libFuzzer's driver (tests/fuzz/, built
// with MRMS_BUILD_FUZZERS) and into the regression test of the normal build, which feeds
// it every committed seed and every crashing input kept under regressions/.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "src/common/errors.h"

namespace mrms::fuzz {

// Runs the code under test on one input; returns true if it was accepted, false if it was
// rejected with an InputError. Any other exception propagates.
bool fuzz_one(const std::string& input);

// fuzz_one with the policy above: true = accepted, false = rejected with an InputError.
inline bool run_one(const uint8_t* data, size_t size) {
  try {
    return fuzz_one(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace mrms::fuzz

#ifdef MRMS_FUZZ_DRIVER
// libFuzzer's entry point: anything but InputError escaping fuzz_one is reported and
// aborts, so libFuzzer records the input as a crash.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    mrms::fuzz::run_one(data, size);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz finding: uncaught exception (not mrms::InputError): %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz finding: uncaught exception of unknown type\n");
    std::abort();
  }
  return 0;
}
#endif
