#pragma once
// Weaving analysis and re-grasp planning (paper §5): Algorithm 4 (WEAVE), the warp check
// of Lemma 20, the Lemma 16 verification and the counts of Theorem 19. Pure functions of a
// Gauss code; docs/weaving.md explains how the algorithm's wording is read.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/codes/gauss_code.hpp"

namespace knot::core {

// The end of the open string from which Algorithm 4 removes crossings (step 1).
enum class WeaveEnd { Left, Right };

// Name of an end: "left" or "right".
const char* weaveEndName(WeaveEnd e);

// What a crossing is in the division into warp and weft stages (paper §5.2).
enum class CrossingRole { Warp, Weft };

// One removal of Algorithm 4 (step 2): the crossing whose pass is at the chosen end.
struct WeaveStep {
  int label = 0;        // crossing label in the normalised code
  bool over = false;    // sign of the end pass that was removed (the "crossing to be removed")
  CrossingRole role = CrossingRole::Warp;
  int sequence = -1;    // index into WeaveResult::sequences for weft crossings, -1 for warp
  bool last = false;    // the lone crossing left at the end (step 4), formed by a Reidemeister I twist
};

// Lemma 20 (paper §5.5): a sub-code can be laid out by a fixed-base arm without re-grasp
// when, read from the end where laying starts, every label i has i⁻ before i⁺ (each
// crossing is formed by laying its later pass on top of the earlier one).
struct WarpCheck {
  std::vector<Pass> code;       // the sub-code checked, labels as in the full code
  bool fromStart = true;        // read from the string's start (true) or from its end
  std::vector<int> violations;  // labels whose over pass is met first, ascending
  std::vector<int> kinks;       // violations that are Reidemeister I kinks (see checkWarp)
  int twist = 0;                // the label closed first, formed by a twist; 0 if none
  // Lemma 20 holds for every label.
  bool passes() const { return violations.empty(); }
  // Lemma 20 holds except at Reidemeister I kinks and the first twist, which a twist of
  // the string forms (paper §5.3: "formed by a type I Reidemeister move").
  bool layable() const;
};

// Lemma 20's check on a sub-code read from its start (fromStart) or its end. A violating
// label is a kink when its two passes become adjacent after repeatedly deleting adjacent
// pairs of one label (Reidemeister I moves); the twist is the label whose second pass is
// met first: when it is formed nothing else is, so a twist forms it with either sign.
WarpCheck checkWarp(const std::vector<Pass>& subCode, bool fromStart);

// Outcome of the Lemma 16 verification on one WEAVE result.
enum class Lemma16 {
  NotApplicable,  // the result has no or several weaving sequences
  Holds,          // single sequence, and the warp left is layable (Lemma 20) from one end
                  // or the other, so it is a monotone diagram: the knot is untied
  Fails,          // single sequence, but the warp left is layable from neither end
};

// Name of a Lemma 16 outcome: "n/a", "holds" or "fails".
const char* lemma16Name(Lemma16 l);

// The result of Algorithm 4 from one end of an open code.
struct WeaveResult {
  GaussCode code;                          // the normalised code analysed; labels refer to it
  WeaveEnd end = WeaveEnd::Right;
  std::vector<WeaveStep> steps;            // the k removals, in removal order
  std::vector<std::vector<int>> sequences; // weaving sequences, labels in removal order
  std::vector<bool> straight;              // straight[i]: the stretch of string through
                                           // sequence i does not cross itself (see
                                           // stretchIsSimple), so one straight drag forms it
  std::vector<int> weft;                   // weft labels in removal order
  std::vector<int> warp;                   // warp labels in removal order
  std::vector<CrossingRole> roles;         // roles[label - 1]
  WarpCheck warpCheck;                     // Lemma 20 on the code less its weft crossings,
                                           // read from the end opposite to `end`
  Lemma16 lemma16 = Lemma16::NotApplicable;

  // m: the number of weaving sequences, a sufficient number of re-grasps (paper §5.3).
  int regrasps() const { return static_cast<int>(sequences.size()); }
  // Theorem 19: segments for tying with m re-grasps, 2k − 1 + 2m.
  int segmentBound() const { return 2 * code.crossingCount() - 1 + 2 * regrasps(); }
  // Fingers at the vertices of those segments, 2k + 2m.
  int fingerCount() const { return segmentBound() + 1; }
  // Theorem 19: the bound on fingers, fewer than 6k − 2.
  int fingerBound() const { return 6 * code.crossingCount() - 2; }
  // Lemma 18: segments of the configuration rearranged by Algorithm 5, at most 2k − 1.
  int alignedSegmentBound() const { return 2 * code.crossingCount() - 1; }
};

// Where each label's passes are in a sequence of passes, and Lemma 17's test on its spans:
// O(n log n) to build, then O(log k) per label and O(1) per span.
class PassIndex {
 public:
  explicit PassIndex(const std::vector<Pass>& passes);
  // Indices of the two passes of `label` (first < second). Requires a present label.
  std::array<std::size_t, 2> positions(int label) const;
  // The pass of `label` that WEAVE from `end` removes: its second from the right end, its
  // first from the left.
  std::size_t removalPass(int label, WeaveEnd end) const;
  // No label has both passes among passes lo..hi (lo ≤ hi < n).
  bool simple(std::size_t lo, std::size_t hi) const { return closeAfter_[lo] > hi; }

 private:
  std::vector<std::pair<int, std::array<std::size_t, 2>>> labels_;  // by label
  std::vector<std::size_t> closeAfter_;  // [i]: least second pass of a label first met at i or later
};

// Lemma 17 at the level of passes: the stretch of the code from the first to the last of
// the passes removed for `labels` (WEAVE from `end`) holds no label twice. Lemma 17 says a
// label appears once in a sequence; this stretch can still cross itself (6_1's code).
bool stretchIsSimple(const GaussCode& code, const std::vector<int>& labels, WeaveEnd end);
// The same on an index of the code's passes (O(|labels| log k)).
bool stretchIsSimple(const PassIndex& index, const std::vector<int>& labels, WeaveEnd end);

// Algorithm 4 (paper §5.3): WEAVE from one end. The code is normalised first.
WeaveResult weave(const GaussCode& code, WeaveEnd end);

// True if `a` is a strictly better plan than `b`: fewer re-grasps; or as many and a warp
// layable from its laying end (WarpCheck::layable) where b's is not; or, that too equal,
// every sequence straight where b has one that is not.
bool betterWeave(const WeaveResult& a, const WeaveResult& b);

// The better of WEAVE from the left and from the right end; the right end (the paper's
// worked direction) on a tie.
WeaveResult weaveBest(const GaussCode& code);

// WEAVE over every cut of a closed code.
struct CutWeave {
  std::size_t cut = 0;   // ClosedGaussCode::cut(cut) gives the open code analysed
  WeaveResult result;    // the better of the two ends of that cut
};

// The best cut of a closed code (betterWeave, ties to the smallest cut index).
CutWeave weaveBestCut(const ClosedGaussCode& closed);

// The least rotation p > 0 of a closed code's 2k passes that maps it onto itself up to its
// labels (each pass keeps over or under, and the distance on to its partner); p divides
// 2k, and 2k when no smaller rotation does (0 for no passes). T(2,k): 2.
std::size_t rotationPeriod(const ClosedGaussCode& closed);

}  // namespace knot::core
