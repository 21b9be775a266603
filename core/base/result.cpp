#include "core/base/result.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace knot::core {

std::string describe(const Error& e, const std::string& input) {
  std::ostringstream os;
  if (e.offset) os << "column " << (*e.offset + 1) << ": ";
  os << e.message;
  if (e.offset && !input.empty() && input.find('\n') == std::string::npos && *e.offset <= input.size())
    os << '\n' << caretExcerpt(input, *e.offset, e.length);
  return os.str();
}

std::string caretExcerpt(std::string_view line, std::size_t offset, std::size_t length) {
  // At most 40 bytes before the position and 60 from it, so the caret stays in view.
  const std::size_t from = offset > 40 ? offset - 40 : 0;
  const std::size_t to = std::min(line.size(), offset + 60);
  const std::string head = from > 0 ? "…" : "", tail = to < line.size() ? "…" : "";
  std::string out = "  " + head + printable(line.substr(from, to - from)) + tail + "\n  " +
                    std::string(offset - from + (from > 0 ? 1 : 0), ' ') + '^';
  if (length > 1 && to > offset) out += std::string(std::min<std::size_t>(length, to - offset) - 1, '~');
  return out;
}

std::string shown(std::string_view text, std::size_t max) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (out.size() >= max) {
      out += "…";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

std::string printable(std::string_view message) {
  std::string out;
  for (char ch : message) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace knot::core
