#pragma once
// Parsing knot codes: the paper's notation, O/U, KnotInfo signed integers and DT codes.
// The accepted syntax is documented in docs/notation.md.

#include <cstddef>
#include <optional>
#include <string_view>

#include "core/codes/gauss_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// The notation a code was written in.
enum class CodeFormat {
  Paper,      // 1+ 2- 3+ 1- 2+ 3-, also 1^+ 2^-   (open string)
  OverUnder,  // O1 U2 O3 U1 O2 U3                 (open string)
  Signed,     // {1, -2, 3, -1, 2, -3}             (KnotInfo's closed Gauss code)
  DT,         // 4 6 2 or [4, 6, 2]                (Dowker–Thistlethwaite, closed)
  PD,         // [[1,5,2,4],[3,1,4,6],[5,3,6,2]]   (planar diagram, closed; core/codes/pd_code.hpp)
};

// A parsed code: always an open string, normalised (labels 1..k by first appearance), plus the closed code it was cut from when the
// input described a closed knot.
// The most crossings a code may have (each notation is checked as it is read): beyond
// it the realizability test alone would need gigabytes.
constexpr std::size_t kMaxCrossings = 50000;

struct ParsedCode {
  GaussCode open;
  std::optional<ClosedGaussCode> closed;
  CodeFormat format = CodeFormat::Paper;
};

// Parses any supported notation. Closed inputs (signed integers, DT) are cut just
// before pass `cut` (0 ≤ cut < 2k) and relabelled by first appearance. Errors carry
// the byte offset of the offending token.
Result<ParsedCode> parseKnotCode(std::string_view text, std::size_t cut = 0);

// The open string cut from `closed` just before pass `cut`; an error if cut ≥ 2k.
Result<GaussCode> cutClosedCode(const ClosedGaussCode& closed, std::size_t cut);

// Parses an open-string Gauss code in paper, O/U or signed notation (no DT).
Result<GaussCode> parseGaussCode(std::string_view text);

// Parses a DT code. Entries must be a permutation of 2, 4, …, 2n up to sign; a negative
// entry marks a crossing where the even-numbered pass goes over (non-alternating).
Result<ClosedGaussCode> parseDTCode(std::string_view text);

// Closed Gauss code of a DT code (odd passes over unless the entry is negative).
Result<ClosedGaussCode> closedCodeFromDT(const std::vector<int>& dt);

}  // namespace knot::core
