#pragma once
// The invariants knotbench computes for naming a knot, each exact and each within a
// budget of work estimated before it starts: the Jones polynomial, the Alexander
// polynomial and determinant, and the signature. Conventions: docs/notation.md.

#include <optional>
#include <string>
#include <vector>

#include "core/codes/alexander.hpp"
#include "core/codes/jones.hpp"
#include "core/codes/signed_code.hpp"

namespace knot::core {

// Whether an invariant is computed.
enum class InvariantMode {
  Auto,   // if its estimated work is within the budget; else skipped, saying so
  Force,  // whatever it costs
  Skip,   // never
};

// "auto", "force" or "skip".
const char* invariantModeName(InvariantMode m);
// The mode called `name`, if any.
std::optional<InvariantMode> invariantModeFromName(const std::string& name);

// Which invariants, and how much work each may take.
struct InvariantOptions {
  InvariantMode jones = InvariantMode::Auto;
  InvariantMode exact = InvariantMode::Auto;  // the Alexander polynomial and the signature
  // Budgets in estimated operations (estimateJonesCost, alexanderCost, signatureCost): the
  // defaults take about a second each on one core.
  double jonesBudget = 3e8;
  double exactBudget = 3e9;
  // Called while the Jones polynomial is computed, when its estimated work is over 3·10^7.
  BracketProgress jonesProgress;
};

// The invariants of one diagram; an absent one says why in its note: "skipped: …" past
// its budget or by request, else the error that stopped it.
struct KnotInvariants {
  std::optional<LaurentPolynomial> jones;
  std::string jonesNote;
  std::optional<BigLaurent> alexander;
  std::optional<BigInt> determinant;  // |Δ(−1)|, with the Alexander polynomial
  std::string alexanderNote;
  std::optional<int> signature;
  std::string signatureNote;
};

// Computes the invariants of a planar signed code (the knot as its signs draw it: with
// signs from a Gauss code's embedding, the Jones polynomial and the signature are those of
// one of the mirror images of each knot unit).
KnotInvariants computeInvariants(const SignedCode& code, const InvariantOptions& options = {});

// The invariants of a connected sum from its summands': the Jones and Alexander
// polynomials and the determinant multiply, the signatures add. One that a summand lacks
// (or a Jones coefficient past 64 bits) is missing, with a note saying why. Multiplying
// out many summands is work too: its estimate is held to the same budgets (the Jones
// polynomial's to jonesBudget, the Alexander polynomial's to exactBudget).
KnotInvariants connectedSumInvariants(const std::vector<KnotInvariants>& summands,
                                      const InvariantOptions& options = {});

}  // namespace knot::core
