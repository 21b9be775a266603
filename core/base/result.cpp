#include "core/base/result.hpp"

#include <sstream>

namespace knot::core {

std::string describe(const Error& e, const std::string& input) {
  std::ostringstream os;
  if (e.offset) os << "column " << (*e.offset + 1) << ": ";
  os << e.message;
  if (e.offset && !input.empty() && input.find('\n') == std::string::npos) {
    os << "\n  " << input << "\n  " << std::string(*e.offset, ' ') << '^';
    if (e.length > 1) os << std::string(e.length - 1, '~');
  }
  return os.str();
}

}  // namespace knot::core
