// src/common/build_info.h: the version written at build time.
#include "src/common/build_info.h"

#include <gtest/gtest.h>

#include <string>

namespace {

// MRMS_VERSION is CMake's project version, given to the tests on their command line
TEST(BuildInfoTest, VersionNumberIsTheProjectVersion) { EXPECT_EQ(std::string(mrms::suite_version_number()), MRMS_VERSION); }

TEST(BuildInfoTest, SuiteVersionIsTheNumberAndTheGitDescription) {
  const std::string v = mrms::suite_version();
  const std::string head = std::string(MRMS_VERSION) + " (git";
  ASSERT_EQ(v.rfind(head, 0), 0u) << v;
  EXPECT_EQ(v.back(), ')') << v;
  // "(git: not available)" or "(git <describe>)" with a non-empty description
  const std::string rest = v.substr(head.size());
  EXPECT_TRUE(rest == ": not available)" || (rest.size() > 2 && rest[0] == ' ')) << v;
}

}  // namespace
