// The renderer of a build configured with -DMRMS_WITH_RENDERING=OFF: the one source file the
// option swaps (sim/render/offscreen_context_disabled.cc), compiled into this executable
// alone, so that a normal build tests it too.
#include <gtest/gtest.h>

#include <string>

#include "sim/render/offscreen_context.h"
#include "src/common/errors.h"

namespace mrms::render {
namespace {

TEST(OffscreenContextDisabledTest, SaysItIsNotBuiltAndMakesNoContext) {
  EXPECT_FALSE(offscreen_rendering_built());
  try {
    OffscreenContext context(nullptr, 64, 48);
    FAIL() << "a context was made without a renderer";
  } catch (const ExternalToolError& e) {
    EXPECT_NE(std::string(e.what()).find("-DMRMS_WITH_RENDERING=OFF"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mrms::render
