#pragma once
// The one check that a robot file is XML at all, shared by the URDF route, the MJCF route
// and the MJCF element reader: well-formed, and nested at most TINYXML2_MAX_ELEMENT_DEPTH
// (100) elements deep. tinyxml2 is the parser MuJoCo reads MJCF with, and it stops at that
// depth; urdfdom parses with tinyxml (1), which recurses once per nesting level, so the URDF
// route must never hand it deeper text. Errors carry the line of the text given, which is
// the user's file.

#include <string>

namespace tinyxml2 {
class XMLDocument;
}

namespace mrms {

// Parses `text` into `doc`. Throws InputError "WHAT: not well-formed XML (ERROR at line N)"
// or "WHAT: XML elements nested deeper than 100 levels (line N)" (`what` names the text,
// e.g. "MJCF", "URDF").
void parse_xml_document(const std::string& text, const std::string& what, tinyxml2::XMLDocument* doc);

}  // namespace mrms
