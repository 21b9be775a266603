#pragma once
// Naming a knot from its code: the closure is simplified by Reidemeister moves, split
// into its diagram factors, and each factor's invariants (Jones, Alexander, determinant,
// signature) and diagram are looked up in the built-in table of the prime knots to 10
// crossings and in a user table. Method and conventions: docs/notation.md.

#include <string>
#include <vector>

#include "core/base/result.hpp"
#include "core/codes/catalog.hpp"
#include "core/codes/invariants.hpp"
#include "core/codes/knot_table.hpp"
#include "core/codes/reidemeister.hpp"

namespace knot::core {

// Which of a knot and its mirror image a code is, against a table's entry.
enum class Chirality {
  Table,         // the table's knot, as its PD code draws it
  Mirror,        // the mirror image of the table's knot
  Amphichiral,   // the diagram is the table's and its mirror image's both
  Undetermined,  // not decided (FactorIdentification::chiralityNote says why)
};

// "table", "mirror", "amphichiral" or "undetermined".
const char* chiralityName(Chirality c);

// How one diagram factor of the knot was named.
struct FactorIdentification {
  SignedCode code;            // the factor, simplified
  KnotInvariants invariants;  // of the factor
  // The table knots (and "unknot") whose invariants the factor's match, or the one whose
  // diagram it is; the factor is named when there is exactly one.
  std::vector<std::string> candidates;
  std::string source;      // the table of the one candidate ("built-in" or a file)
  bool byDiagram = false;  // its diagram is the candidate's: a proof, up to mirror image
  Chirality chirality = Chirality::Undetermined;
  std::string chiralityNote;  // why, in words
  std::string note;           // for no candidate, or several: what is known

  // The one candidate, "m" before it for the mirror image ("m3_1"); "" if not named.
  std::string name() const;
};

// How a knot was named.
struct Identification {
  bool signsKnown = false;    // the crossing signs came with the knot (a PD code, a table name)
  Simplification simplified;  // the closure, simplified
  bool unknot = false;        // proven: the simplification leaves no crossing
  std::vector<FactorIdentification> factors;  // the simplified code's diagram factors
  KnotInvariants invariants;                  // of the whole knot, from the simplified code
  // "3_1", "m3_1", "3_1#4_1", "unknot"; "" unless every factor is named.
  std::string name;
  // The open code's knot units (paper §2.2), when there are several, and each one's name.
  std::vector<KnotUnit> units;
  std::vector<std::string> unitNames;
};

// What identification compares with and how much it computes.
struct IdentifyOptions {
  InvariantOptions invariants;
  SimplifyOptions simplify;
  const KnotTable* table = nullptr;  // a user table, compared after the built-in one
};

// Names the closure of a planar signed code; `signsKnown` says whether its signs are the
// knot's (else they are one embedding's: each factor is named up to mirror image).
Result<Identification> identifyCode(const SignedCode& code, bool signsKnown,
                                    const IdentifyOptions& options = {});

// The signed code of a resolved knot, pass i being pass i of its open code: the diagram's
// signs when it has one (`signsKnown` true), else the open code's embedding.
// Error::input("no planar diagram: …") for a code without one.
Result<SignedCode> signedOpenCode(const ResolvedKnot& knot, bool& signsKnown);

// Names a resolved knot: identifyCode on its signed code, and each knot unit of the open
// code named on its own when there are several.
Result<Identification> identifyKnot(const ResolvedKnot& knot, const IdentifyOptions& options = {});

}  // namespace knot::core
