#pragma once
// "Did you mean": the nearest of a set of names to a misspelt word, by edit distance.
// The one implementation the CLI (unknown commands and options), the command language
// (commands, options, values, variables) and the catalog (knot names) share.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace knot::core {

// Edit distance between two words, ignoring ASCII case: insertions, deletions,
// substitutions and swaps of two neighbouring letters ("inof" is one edit from "info"),
// each one edit (the optimal string alignment distance).
std::size_t editDistance(std::string_view a, std::string_view b);

// Finds the candidate nearest to `word`, among those at most `maxDistance` edits away;
// the first of equally near candidates wins. A candidate whose length differs from the
// word's by more than the best distance so far is skipped without comparing it, so a
// long word costs no more than its length against each name.
class NearestName {
 public:
  // `prefixes`: a candidate that starts with the word (of 3 letters or more) counts as one
  // edit away ("elev" for "elevation").
  NearestName(std::string_view word, std::size_t maxDistance, bool prefixes = false);
  void consider(std::string_view candidate);
  // The nearest candidate so far, or "" when none is near enough.
  const std::string& best() const { return best_; }

 private:
  std::string word_;
  std::size_t bound_;  // candidates must be nearer than this
  bool prefixes_;
  std::string best_;
};

// The candidate closest to `word`, if close enough to be a plausible typo (about one edit
// per three letters, at least one and at most three; a prefix counts as one); else "".
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" when nothing is close.
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace knot::core
