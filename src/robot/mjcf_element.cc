#include "src/robot/mjcf_element.h"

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
