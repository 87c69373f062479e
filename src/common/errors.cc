#include "src/common/errors.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>

namespace mrms {

int report_current_exception(const std::string& tool) {
  const char* t = tool.c_str();
  try {
    throw;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", t, e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", t, e.what());
    return kExitBadInput;
  } catch (const ExternalToolError& e) {
    std::fprintf(stderr, "%s: error: %s\n", t, e.what());
    return kExitExternalTool;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory\n", t);
    return kExitInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", t, e.what());
    return kExitInternal;
  } catch (...) {
    std::fprintf(stderr, "%s: internal error: unknown exception\n", t);
    return kExitInternal;
  }
}

void check_failed(const char* expr, const char* file, int line, const std::string& msg) {
  std::fprintf(stderr, "internal error: %s:%d: check '%s' failed: %s\n", file, line, expr, msg.c_str());
  std::abort();
}

}  // namespace mrms
