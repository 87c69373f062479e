#include "src/robot/mjcf_element.h"

#include <tinyxml2.h>

#include "src/common/errors.h"
#include "src/common/xml_escape.h"

namespace mrms {

const std::string* MjcfElement::get(const std::string& name) const {
  for (const auto& [k, v] : attributes)
    if (k == name) return &v;
  return nullptr;
}

MjcfElement* find_body(std::vector<MjcfElement>* elements, const std::string& name) {
  for (MjcfElement& e : *elements) {
    if (e.tag == "body") {
      const std::string* n = e.get("name");
      if (n && *n == name) return &e;
    }
    if (MjcfElement* found = find_body(&e.children, name)) return found;
  }
  return nullptr;
}

namespace {

MjcfElement from_xml(const tinyxml2::XMLElement& x) {
  MjcfElement e{x.Name(), {}, {}};
  for (const tinyxml2::XMLAttribute* a = x.FirstAttribute(); a; a = a->Next()) e.set(a->Name(), a->Value());
  for (const tinyxml2::XMLElement* c = x.FirstChildElement(); c; c = c->NextSiblingElement()) e.children.push_back(from_xml(*c));
  return e;
}

void write(const MjcfElement& e, int depth, std::string* out) {
  const std::string ind(2 * static_cast<size_t>(depth), ' ');
  *out += ind + "<" + e.tag;
  for (const auto& [k, v] : e.attributes) *out += " " + k + "=\"" + xml_escape(v) + "\"";
  // a body is a container even when empty (MuJoCo accepts both; one form for all bodies)
  if (e.children.empty() && e.tag != "body") {
    *out += "/>\n";
    return;
  }
  *out += ">\n";
  for (const MjcfElement& c : e.children) write(c, depth + 1, out);
  *out += ind + "</" + e.tag + ">\n";
}

}  // namespace

std::vector<MjcfElement> parse_mjcf_elements(const std::string& text, const std::string& what) {
  tinyxml2::XMLDocument doc;
  // one root around the siblings: the fragment need not have a single element
  const std::string wrapped = "<fragment>" + text + "</fragment>";
  if (doc.Parse(wrapped.c_str(), wrapped.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(what + ": not well-formed XML (" + std::string(doc.ErrorStr()) + ")");
  std::vector<MjcfElement> out;
  for (const tinyxml2::XMLElement* c = doc.RootElement()->FirstChildElement(); c; c = c->NextSiblingElement())
    out.push_back(from_xml(*c));
  return out;
}

std::string write_mjcf(const MjcfElement& element, int depth) {
  std::string out;
  write(element, depth, &out);
  return out;
}

std::string write_mjcf(const std::vector<MjcfElement>& elements, int depth) {
  std::string out;
  for (const MjcfElement& e : elements) write(e, depth, &out);
  return out;
}

}  // namespace mrms
