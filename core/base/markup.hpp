#pragma once
// Escaping text for XML and HTML (SVG files, the HTML report).

#include <string>

namespace knot::core {

// `s` with & < > " ' replaced by entities, safe in XML or HTML text and attribute values.
std::string escapeMarkup(const std::string& s);

}  // namespace knot::core
