#pragma once
// Escaping text for XML/HTML attribute values and content (MJCF generation, HTML reports).

#include <string>
#include <string_view>

namespace mrms {

// Replaces & < > " with their entities.
std::string xml_escape(std::string_view text);

}  // namespace mrms
