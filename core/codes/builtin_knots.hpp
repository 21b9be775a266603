#pragma once
// The built-in table of the prime knots to 10 crossings, KnotInfo's data embedded at
// build time from assets/knots/knots_upto10.tsv (C. Livingston and A. H. Moore, KnotInfo:
// Table of Knot Invariants), with the invariants knotbench adds to it.

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.hpp"
#include "core/codes/jones.hpp"
#include "core/codes/pd_code.hpp"
#include "core/codes/signed_code.hpp"

namespace knot::core {

// One prime knot of the built-in table.
struct TableKnot {
  std::string name;   // KnotInfo's name, e.g. "8_19"
  int crossings = 0;  // the crossing number
  bool alternating = false;
  std::string dt;             // KnotInfo's DT code, as written
  PlanarDiagram pd;           // KnotInfo's PD code: it fixes the chirality the table means
  SignedCode code;            // the PD code's walk with its signs (signedCodeOfPD)
  LaurentPolynomial jones;    // KnotInfo's Jones polynomial, of `pd`
  std::string alexander;      // Conway-normalised Alexander polynomial, text form
  long long determinant = 0;  // |Δ(−1)|
  int signature = 0;          // of `pd` (a positive knot's is negative)
  // Canonical keys (canonicalKey) of the PD diagram with its signs, of its mirror image,
  // and of the classical codes of the PD and DT diagrams.
  std::string signedKey, mirrorKey, classicalKey, dtKey;
};

// The table, in KnotInfo's order (3_1, 4_1, 5_1, …, 10_165), parsed once. An error
// (Error::internal or the table parser's, naming the asset's line) only if the embedded
// asset is damaged: a bug the tests catch.
const Result<std::vector<TableKnot>>& builtinKnots();

// The knot named `name` (KnotInfo's spelling, e.g. "10_165"), or nullptr.
const TableKnot* findBuiltinKnot(std::string_view name);

// Where the table comes from, for reports and --help: "KnotInfo (C. Livingston and A. H.
// Moore, KnotInfo: Table of Knot Invariants), 249 prime knots to 10 crossings".
std::string builtinKnotsSource();

}  // namespace knot::core
