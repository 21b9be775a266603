#pragma once
// Planar diagram (PD) codes of knots, in KnotInfo's convention, and their conversion to
// and from closed Gauss codes.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "core/codes/gauss_code.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// One crossing of a planar diagram: its four edge labels counter-clockwise, starting
// at the incoming under-strand (KnotInfo's convention: the under-strand runs a → c).
struct PDCrossing {
  std::array<int, 4> edges{};  // a, b, c, d
  // +1 positive (right-handed): the over-strand runs d → b; -1 negative: it runs b → d.
  int sign = 0;
  bool operator==(const PDCrossing& o) const { return edges == o.edges && sign == o.sign; }
};

// A knot diagram as a list of crossings whose edges are labelled by positive integers;
// each label names one arc between two crossings and appears exactly twice. Built only
// by the functions below, which orient the over-strands and set the signs.
struct PlanarDiagram {
  std::vector<PDCrossing> crossings;

  // Sum of the crossing signs.
  int writhe() const;
  // KnotInfo's text form, e.g. "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]".
  std::string toString() const;
  // The mirror image: every crossing switched (signs negated).
  PlanarDiagram mirrored() const;
};

// Validates four-edge crossings as a one-component planar diagram (each label twice,
// consistent orientation along every under-strand) and derives orientations and signs.
Result<PlanarDiagram> planarDiagramFromCrossings(const std::vector<std::array<int, 4>>& crossings);

// Parses a PD code such as "[[1,5,2,4],[3,1,4,6],[5,3,6,2]]" (also with braces, or in
// KnotTheory's "PD[X[1,5,2,4], ...]"). Errors carry the byte offset of the bad token.
Result<PlanarDiagram> parsePDCode(std::string_view text);

// The planar diagram of a closed code whose passes carry labels 1..k, crossing `label`
// having sign signs[label-1] (+1/-1) for the orientation of the pass order. Edge i+1
// enters pass i, so gaussCodeFromPD gives the passes back in order. The signs must be
// those of a planar realisation (e.g. from embedDiagram), else the result is no planar diagram.
PlanarDiagram planarDiagramFromPasses(const std::vector<Pass>& passes, const std::vector<int>& signs);

// The closure of a braid on `strands` strands (diagrams for tests and benchmarks): word
// entry +i (or -i) crosses strands i and i+1 (1 ≤ i < strands), the strand moving from
// position i to i+1 passing over (under), a positive (negative) crossing.
// Error::input if the closure is not a knot (one component) or the word is empty.
Result<PlanarDiagram> braidClosureDiagram(int strands, const std::vector<int>& word);

// A closed Gauss code together with the sign of each of its crossings.
struct SignedGaussCode {
  ClosedGaussCode code;    // labels 1..k by first appearance
  std::vector<int> signs;  // signs[label-1], +1 or -1
};

// Walks a PD diagram from its smallest edge label along the orientation and records
// each pass (over or under) and each crossing's sign; crossings are numbered by first
// appearance. Requires at least one crossing.
Result<SignedGaussCode> gaussCodeFromPD(const PlanarDiagram& pd);

// The parsed form of a PD diagram: its walk from the smallest edge label (format PD),
// cut just before pass `cut` (0 ≤ cut < 2k) and relabelled by first appearance.
Result<ParsedCode> parsedCodeOfPD(const PlanarDiagram& pd, std::size_t cut = 0);

// True if `text` looks like a PD code ("[[", "{{" or "X[" once blanks are removed).
bool looksLikePDCode(std::string_view text);

}  // namespace knot::core
