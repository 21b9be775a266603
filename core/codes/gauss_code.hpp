#pragma once
// Gauss codes of knots tied in an open string (paper §2), and of closed knots.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.hpp"

namespace knot::core {

// One pass of the string through a crossing: the crossing's label and over/under.
struct Pass {
  int label = 0;     // crossing label, 1..k once normalised
  bool over = true;  // true: the string passes over (i⁺); false: under (i⁻)
  bool operator==(const Pass& o) const { return label == o.label && over == o.over; }
  bool operator!=(const Pass& o) const { return !(*this == o); }
};

// How a code is written out.
enum class Notation {
  Paper,     // 1+ 2- 3+ 1- 2+ 3-
  OverUnder, // O1 U2 O3 U1 O2 U3
  Signed,    // 1 -2 3 -1 2 -3 (KnotInfo: positive = over)
};

// A knot unit (paper §2.2): a connected stretch of the code in which every label
// appears twice, given as the half-open range [begin, end) of pass indices.
struct KnotUnit {
  std::size_t begin = 0;
  std::size_t end = 0;
};

class ClosedGaussCode;

// The sequence of passes along an open string (a long knot). Invariant: every label
// appears exactly twice, once over and once under. Labels are positive integers but
// need not be 1..k until normalised().
class GaussCode {
 public:
  GaussCode() = default;

  // Validates the passes: each label twice, once over and once under.
  static Result<GaussCode> fromPasses(std::vector<Pass> passes);

  const std::vector<Pass>& passes() const { return passes_; }
  const Pass& operator[](std::size_t i) const { return passes_[i]; }
  // Number of passes, 2k.
  std::size_t size() const { return passes_.size(); }
  bool empty() const { return passes_.empty(); }
  // Number of crossings, k.
  int crossingCount() const { return static_cast<int>(passes_.size() / 2); }

  // Labels renumbered 1..k by first appearance.
  GaussCode normalized() const;
  bool isNormalized() const;
  // Over and under swapped at every crossing (the mirror image in the diagram plane).
  GaussCode mirrored() const;
  // The same string walked from the other end, normalised.
  GaussCode reversed() const;
  // The closed code obtained by joining the two ends outside the diagram.
  ClosedGaussCode closure() const;

  // Indices of the two passes of `label` (first < second). Requires a present label.
  std::array<std::size_t, 2> positionsOf(int label) const;
  // Index of the pass of `label` that is over (or under).
  std::size_t overPosition(int label) const;
  std::size_t underPosition(int label) const;

  // Knot units (paper §2.2): the finest split of the code into stretches that are
  // closed (each label in a stretch appears twice in it). Consecutive units are
  // joined by bridges.
  std::vector<KnotUnit> knotUnits() const;

  std::string toString(Notation n = Notation::Paper) const;

  bool operator==(const GaussCode& o) const { return passes_ == o.passes_; }
  bool operator!=(const GaussCode& o) const { return !(*this == o); }

 private:
  explicit GaussCode(std::vector<Pass> p) : passes_(std::move(p)) {}
  std::vector<Pass> passes_;
  friend class ClosedGaussCode;
};

// A Gauss code read cyclically: a closed knot. A cut point turns it into an open string.
class ClosedGaussCode {
 public:
  ClosedGaussCode() = default;
  static Result<ClosedGaussCode> fromPasses(std::vector<Pass> passes);

  const std::vector<Pass>& passes() const { return passes_; }
  std::size_t size() const { return passes_.size(); }
  int crossingCount() const { return static_cast<int>(passes_.size() / 2); }

  // The open string cut just before pass `cut` (0 ≤ cut < 2k), relabelled by first
  // appearance. Cut 0 is "before the first pass".
  GaussCode cut(std::size_t cut = 0) const;

  std::string toString(Notation n = Notation::Signed) const;

 private:
  std::vector<Pass> passes_;
};

// Formats one pass in a notation, e.g. "3+", "U3" or "-3".
std::string formatPass(const Pass& p, Notation n);

}  // namespace knot::core
