#pragma once
// Counts in messages: "1 pass lies", "3 passes lie". Every message that prints a count
// with its noun uses this, so that no message says "1 passes".

#include <string>
#include <string_view>

namespace knot::core {

// "N WORDS" with `one` for 1 and `many` otherwise (0 too: "0 frames"):
// counted(1, "pass lies", "passes lie") is "1 pass lies".
std::string counted(long long n, std::string_view one, std::string_view many);

// The plural of a regular noun: counted(n, "frame") is "1 frame" or "2 frames".
inline std::string counted(long long n, std::string_view one) {
  return counted(n, one, std::string(one) + "s");
}

}  // namespace knot::core
