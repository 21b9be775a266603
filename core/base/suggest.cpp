#include "core/base/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace knot::core {

namespace {

char folded(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

bool startsWithFolded(std::string_view s, std::string_view prefix) {
  if (prefix.size() > s.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (folded(s[i]) != folded(prefix[i])) return false;
  return true;
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
  // Three rows: the one before the previous is for transpositions.
  std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const char x = folded(a[i - 1]), y = folded(b[j - 1]);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (x == y ? 0 : 1)});
      if (i > 1 && j > 1 && x == folded(b[j - 2]) && folded(a[i - 2]) == y) cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

NearestName::NearestName(std::string_view word, std::size_t maxDistance, bool prefixes)
    : word_(word), bound_(maxDistance + 1), prefixes_(prefixes) {}

void NearestName::consider(std::string_view candidate) {
  std::size_t d = bound_;
  if (prefixes_ && word_.size() >= 3 && candidate.size() > word_.size() && startsWithFolded(candidate, word_)) {
    d = 1;
  } else {
    // The distance is at least the difference of the lengths.
    const std::size_t gap =
        word_.size() > candidate.size() ? word_.size() - candidate.size() : candidate.size() - word_.size();
    if (gap >= bound_) return;
    d = editDistance(word_, candidate);
  }
  if (d < bound_) {
    bound_ = d;
    best_ = std::string(candidate);
  }
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  NearestName nearest(word, std::clamp<std::size_t>(word.size() / 3, 1, 3), true);
  for (const std::string& c : candidates) nearest.consider(c);
  return nearest.best();
}

std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string m = closestMatch(word, candidates);
  return m.empty() ? std::string() : " (did you mean '" + m + "'?)";
}

}  // namespace knot::core
