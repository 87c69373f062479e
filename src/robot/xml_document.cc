#include "src/robot/xml_document.h"

#include <tinyxml2.h>

#include "src/common/errors.h"

namespace mrms {

void parse_xml_document(const std::string& text, const std::string& what, tinyxml2::XMLDocument* doc) {
  const tinyxml2::XMLError e = doc->Parse(text.data(), text.size());
  if (e == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
    throw InputError(what + ": XML elements nested deeper than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) +
                     " levels (line " + std::to_string(doc->ErrorLineNum()) + ")");
  if (e != tinyxml2::XML_SUCCESS)
    throw InputError(what + ": not well-formed XML (" + tinyxml2::XMLDocument::ErrorIDToName(e) + " at line " +
                     std::to_string(doc->ErrorLineNum()) + ")");
}

}  // namespace mrms
