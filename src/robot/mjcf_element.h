#pragma once
// A small MJCF element tree. MuJoCo 2.2.2 has no model-editing API (mjSpec came with 3.2),
// so scenes are composed from elements - the robot's body tree made by urdf_to_mjcf.h, the
// parts a scene adds to it - and written out as text once, never edited as text.

#include <string>
#include <utility>
#include <vector>

namespace mrms {

struct MjcfElement {
  std::string tag;                                              // e.g. "body", "geom"
  std::vector<std::pair<std::string, std::string>> attributes;  // in writing order, unescaped
  std::vector<MjcfElement> children;

  // Appends an attribute; returns *this, so attributes chain.
  MjcfElement& set(const std::string& name, const std::string& value) {
    attributes.emplace_back(name, value);
    return *this;
  }
  // The value of an attribute, or nullptr.
  const std::string* get(const std::string& name) const;
};

// The first <body name="NAME"> in depth-first order below (and including) the elements;
// nullptr if there is none.
MjcfElement* find_body(std::vector<MjcfElement>* elements, const std::string& name);

// The elements of an MJCF fragment (sibling elements, e.g. a worldbody's bodies as text),
// attributes in document order and unescaped; comments and text dropped. Throws
// InputError naming `what` for text that is not well-formed XML.
std::vector<MjcfElement> parse_mjcf_elements(const std::string& text, const std::string& what);

// The elements as MJCF text: one element per line, indented by two spaces per level
// starting at `depth`, attribute values escaped (xml_escape.h), elements without children
// self-closed (bodies always get an end tag).
std::string write_mjcf(const MjcfElement& element, int depth);
std::string write_mjcf(const std::vector<MjcfElement>& elements, int depth);

}  // namespace mrms
