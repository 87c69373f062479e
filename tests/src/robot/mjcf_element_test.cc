// Tests src/robot/mjcf_element.h: the text it writes (indentation, escaping, end tags) and
// finding a body by name anywhere in a tree.
#include "src/robot/mjcf_element.h"

#include <gtest/gtest.h>

namespace mrms {
namespace {

TEST(MjcfElementTest, WritesIndentedEscapedElements) {
  MjcfElement body{"body", {{"name", "a&b"}}, {}};
  body.children.push_back(MjcfElement{"geom", {}, {}}.set("type", "sphere").set("size", "0.1"));
  body.children.push_back(MjcfElement{"body", {{"name", "empty"}}, {}});
  EXPECT_EQ(write_mjcf(body, 1),
            "  <body name=\"a&amp;b\">\n"
            "    <geom type=\"sphere\" size=\"0.1\"/>\n"
            "    <body name=\"empty\">\n"
            "    </body>\n"
            "  </body>\n");
}

TEST(MjcfElementTest, FindsABodyByNameAtAnyDepth) {
  std::vector<MjcfElement> roots{MjcfElement{"body", {{"name", "base"}}, {}}};
  roots[0].children.push_back(MjcfElement{"geom", {{"name", "tip"}}, {}});
  roots[0].children.push_back(MjcfElement{"body", {{"name", "link1"}}, {}});
  roots[0].children[1].children.push_back(MjcfElement{"body", {{"name", "tip"}}, {}});
  MjcfElement* tip = find_body(&roots, "tip");
  ASSERT_NE(tip, nullptr);
  EXPECT_EQ(tip->tag, "body");  // the geom of the same name is not a body
  EXPECT_EQ(tip, &roots[0].children[1].children[0]);
  EXPECT_EQ(find_body(&roots, "missing"), nullptr);
}

}  // namespace
}  // namespace mrms
