// Tests src/robot/mjcf_element.h: the text it writes (indentation, escaping, end tags) and
// finding a body by name anywhere in a tree, reading elements back from text.
#include "src/robot/mjcf_element.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "src/common/errors.h"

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

TEST(MjcfElementTest, ReadsWrittenElementsBackUnchanged) {
  // two siblings (a fragment, as a worldbody's bodies), nesting, an escaped value
  std::vector<MjcfElement> roots{MjcfElement{"body", {{"name", "a&b"}, {"pos", "0 0 1"}}, {}}, MjcfElement{"light", {{"dir", "0 0 -1"}}, {}}};
  roots[0].children.push_back(MjcfElement{"geom", {{"type", "sphere"}, {"size", "0.1"}}, {}});
  roots[0].children.push_back(MjcfElement{"body", {{"name", "child"}}, {}});
  const std::string text = write_mjcf(roots, 2);
  const std::vector<MjcfElement> back = parse_mjcf_elements(text, "test bodies");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(*back[0].get("name"), "a&b");  // unescaped when read
  EXPECT_EQ(back[0].children.size(), 2u);
  EXPECT_EQ(write_mjcf(back, 2), text);
  EXPECT_TRUE(parse_mjcf_elements("", "empty").empty());
}

TEST(MjcfElementTest, MalformedTextIsRefusedNamingIt) {
  try {
    parse_mjcf_elements("<body name=\"a\">", "robot bodies");
    FAIL() << "accepted an unclosed element";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot bodies: not well-formed XML"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mrms
