#include "core/base/plural.hpp"

namespace knot::core {

std::string counted(long long n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}

}  // namespace knot::core
