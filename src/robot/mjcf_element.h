#pragma once
// A small MJCF element tree. MuJoCo 2.2.2 has no model-editing API (mjSpec came with 3.2),
// so scenes are composed from elements - the robot's body tree made by urdf_to_mjcf.h, the
// parts a scene adds to it - and written out as text once, never edited as text.

#include <string>
#include <utility>
#include <vector>

namespace tinyxml2 {
class XMLElement;
}

namespace mrms {

struct MjcfElement {
  std::string tag;                                              // e.g. "body", "geom"
  std::vector<std::pair<std::string, std::string>> attributes;  // in writing order, unescaped
  std::vector<MjcfElement> children;
  int line{0};  // line of the start tag in the text it was read from; 0: made here


  // Appends an attribute; returns *this, so attributes chain.
  MjcfElement& set(const std::string& name, const std::string& value) {
    attributes.emplace_back(name, value);
    return *this;
  }
  // The value of an attribute, or nullptr.
  const std::string* get(const std::string& name) const;
  // Sets an attribute: replaces its value where it is, else appends it.
  void assign(const std::string& name, const std::string& value);
  // Removes an attribute; false if there was none.
  bool erase(const std::string& name);
};

// The first <body name="NAME"> in depth-first order below (and including) the elements;
// nullptr if there is none.
MjcfElement* find_body(std::vector<MjcfElement>* elements, const std::string& name);

// The elements of an MJCF fragment (sibling elements, e.g. a worldbody's bodies as text),
// attributes in document order and unescaped; comments and text dropped. Throws
// InputError naming `what` for text that is not well-formed XML.
std::vector<MjcfElement> parse_mjcf_elements(const std::string& text, const std::string& what);

// The root element of an XML document (well-formed and nesting bounded: xml_document.h),
// attributes unescaped, each element with its line. Throws InputError naming `what`.
MjcfElement parse_mjcf_document(const std::string& text, const std::string& what);
// The same for an element of a document already parsed.
MjcfElement mjcf_element_of(const tinyxml2::XMLElement& element);

// The elements as MJCF text: one element per line, indented by two spaces per level
// starting at `depth`, attribute values escaped (xml_escape.h), elements without children
// self-closed (bodies always get an end tag).
std::string write_mjcf(const MjcfElement& element, int depth);
std::string write_mjcf(const std::vector<MjcfElement>& elements, int depth);

// The element as a document with every start tag on its line (MjcfElement::line), where that
// line is not before the text written so far; others follow on the current line. A document
// read with parse_mjcf_document and reduced (elements and attributes removed) keeps the
// user's line numbers, so that MuJoCo's messages about it name the lines of the user's file.
std::string write_mjcf_keeping_lines(const MjcfElement& root);

}  // namespace mrms
