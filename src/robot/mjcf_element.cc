#include "src/robot/mjcf_element.h"

#include <tinyxml2.h>

#include "src/common/errors.h"
#include "src/common/xml_escape.h"
#include "src/robot/xml_document.h"

namespace mrms {

const std::string* MjcfElement::get(const std::string& name) const {
  for (const auto& [k, v] : attributes)
    if (k == name) return &v;
  return nullptr;
}

void MjcfElement::assign(const std::string& name, const std::string& value) {
  for (auto& [k, v] : attributes)
    if (k == name) {
      v = value;
      return;
    }
  attributes.emplace_back(name, value);
}

bool MjcfElement::erase(const std::string& name) {
  for (auto it = attributes.begin(); it != attributes.end(); ++it)
    if (it->first == name) {
      attributes.erase(it);
      return true;
    }
  return false;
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
  MjcfElement e{x.Name(), {}, {}, x.GetLineNum()};
  for (const tinyxml2::XMLAttribute* a = x.FirstAttribute(); a; a = a->Next()) e.set(a->Name(), a->Value());
  for (const tinyxml2::XMLElement* c = x.FirstChildElement(); c; c = c->NextSiblingElement()) e.children.push_back(from_xml(*c));
  return e;
}

// xml_escape, and line breaks as character references: an attribute value never starts a
// new line (the line-keeping writer counts lines)
std::string attribute_value(const std::string& v) {
  std::string out;
  for (const char c : xml_escape(v)) {
    if (c == '\n') out += "&#10;";
    else if (c == '\r') out += "&#13;";
    else out += c;
  }
  return out;
}

void write_start(const MjcfElement& e, std::string* out) {
  *out += "<" + e.tag;
  for (const auto& [k, v] : e.attributes) *out += " " + k + "=\"" + attribute_value(v) + "\"";
}

void write(const MjcfElement& e, int depth, std::string* out) {
  const std::string ind(2 * static_cast<size_t>(depth), ' ');
  *out += ind;
  write_start(e, out);
  // a body is a container even when empty (MuJoCo accepts both; one form for all bodies)
  if (e.children.empty() && e.tag != "body") {
    *out += "/>\n";
    return;
  }
  *out += ">\n";
  for (const MjcfElement& c : e.children) write(c, depth + 1, out);
  *out += ind + "</" + e.tag + ">\n";
}

void write_keeping_lines(const MjcfElement& e, int depth, std::string* out, int* line) {
  if (e.line > *line) {
    out->append(static_cast<size_t>(e.line - *line), '\n');
    *line = e.line;
    out->append(2 * static_cast<size_t>(depth), ' ');
  } else if (!out->empty() && out->back() != '\n' && out->back() != ' ') {
    *out += ' ';
  }
  write_start(e, out);
  if (e.children.empty()) {
    *out += "/>";
    return;
  }
  *out += ">";
  for (const MjcfElement& c : e.children) write_keeping_lines(c, depth + 1, out, line);
  *out += "</" + e.tag + ">";
}

}  // namespace

std::vector<MjcfElement> parse_mjcf_elements(const std::string& text, const std::string& what) {
  // one root around the siblings: the fragment need not have a single element
  const MjcfElement fragment = parse_mjcf_document("<fragment>" + text + "</fragment>", what);
  return fragment.children;
}

MjcfElement parse_mjcf_document(const std::string& text, const std::string& what) {
  tinyxml2::XMLDocument doc;
  parse_xml_document(text, what, &doc);
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) throw InputError(what + ": no XML element");
  return from_xml(*root);
}

MjcfElement mjcf_element_of(const tinyxml2::XMLElement& element) { return from_xml(element); }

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

std::string write_mjcf_keeping_lines(const MjcfElement& root) {
  std::string out;
  int line = 1;
  write_keeping_lines(root, 0, &out, &line);
  return out + "\n";
}

}  // namespace mrms
