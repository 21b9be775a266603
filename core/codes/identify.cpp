#include "core/codes/identify.hpp"

#include <algorithm>
#include <optional>

#include "core/codes/builtin_knots.hpp"
#include "core/codes/signature.hpp"

namespace knot::core {

namespace {

// A knot a factor is compared with: a built-in table knot, a user table's row or the unknot.
struct Reference {
  std::string name;
  std::string source;       // "built-in" or the user table's file
  int crossingNumber = -1;  // known for the built-in table: no diagram has fewer crossings
  int codeCrossings = -1;   // crossings of the diagrams the keys are of
  bool signsKnown = false;  // its diagram carries the signs (a PD code)
  std::optional<LaurentPolynomial> jones;
  std::optional<std::string> alexander;
  std::optional<int> signature;
  std::string signedKey, mirrorKey;
  std::vector<std::string> classicalKeys;
};

const char* kBuiltin = "built-in";

std::vector<Reference> builtinReferences() {
  std::vector<Reference> refs;
  Reference unknot;
  unknot.name = "unknot";
  unknot.source = kBuiltin;
  unknot.crossingNumber = 0;
  unknot.signsKnown = true;
  unknot.jones = LaurentPolynomial::constant(1);
  unknot.alexander = "1";
  unknot.signature = 0;
  refs.push_back(unknot);
  if (!builtinKnots()) return refs;
  for (const TableKnot& k : *builtinKnots()) {
    Reference r;
    r.name = k.name;
    r.source = kBuiltin;
    r.crossingNumber = k.crossings;
    r.codeCrossings = k.crossings;
    r.signsKnown = true;
    r.jones = k.jones;
    r.alexander = k.alexander;
    r.signature = k.signature;
    r.signedKey = k.signedKey;
    r.mirrorKey = k.mirrorKey;
    r.classicalKeys = {k.classicalKey, k.dtKey};
    refs.push_back(std::move(r));
  }
  return refs;
}

// The rows of a user table, with their invariants computed within the budgets.
std::vector<Reference> tableReferences(const KnotTable& table, const InvariantOptions& options) {
  std::vector<Reference> refs;
  for (const KnotTableRow& row : table.rows) {
    Result<SignedCode> code = row.diagram ? signedCodeOfPD(*row.diagram) : signedCodeOfOpen(row.code.open);
    if (!code) continue;  // no planar diagram: nothing to compare with
    Reference r;
    r.name = row.name;
    r.source = table.source;
    r.codeCrossings = code->crossingCount();
    r.signsKnown = row.diagram.has_value();
    const KnotInvariants inv = computeInvariants(code.value(), options);
    r.jones = inv.jones;
    if (inv.alexander) r.alexander = inv.alexander->toString();
    r.signature = inv.signature;
    if (r.codeCrossings <= 40) {
      r.signedKey = canonicalKey(code.value(), true);
      r.mirrorKey = canonicalKey(mirrored(code.value()), true);
      r.classicalKeys = {canonicalKey(code.value(), false)};
    }
    refs.push_back(std::move(r));
  }
  return refs;
}

// Whether the factor's invariants are those of `r` (mirror = +1) or of its mirror image
// (mirror = −1). An invariant missing on either side does not count against.
bool fits(const KnotInvariants& f, const Reference& r, int mirror) {
  if (f.signature && r.signature && *f.signature != mirror * *r.signature) return false;
  if (f.jones && r.jones && *f.jones != (mirror > 0 ? *r.jones : r.jones->mirrored())) return false;
  return true;
}

bool matches(const KnotInvariants& f, const Reference& r) {
  if (f.alexander && r.alexander && f.alexander->toString() != *r.alexander) return false;
  return fits(f, r, 1) || fits(f, r, -1);
}

void decideChirality(FactorIdentification& id, const Reference& r, bool signsKnown, const std::string& key) {
  if (r.name == "unknot") {
    id.chirality = Chirality::Amphichiral;
    id.chiralityNote = "the unknot is its own mirror image";
    return;
  }
  if (!signsKnown && r.signsKnown && !r.classicalKeys.empty() && id.byDiagram &&
      canonicalKey(id.code, false) == r.classicalKeys.front() && r.signedKey == r.mirrorKey) {
    // A classical code is its diagram or that diagram's mirror image; this one is both.
    id.chirality = Chirality::Amphichiral;
    id.chiralityNote = "the diagram is the table's, which is its own mirror image";
    return;
  }
  if (!signsKnown) {
    id.chirality = Chirality::Undetermined;
    id.chiralityNote =
        "the code carries no crossing signs: a Gauss or DT code is the same for a knot and its "
        "mirror image (a PD code fixes them)";
    return;
  }
  if (!r.signsKnown) {
    id.chirality = Chirality::Undetermined;
    id.chiralityNote = "the table's entry for " + r.name + " carries no crossing signs";
    return;
  }
  if (!key.empty() && (key == r.signedKey || key == r.mirrorKey)) {
    const bool table = key == r.signedKey, mirror = key == r.mirrorKey;
    id.chirality = table && mirror ? Chirality::Amphichiral : table ? Chirality::Table : Chirality::Mirror;
    id.chiralityNote = table && mirror ? "the diagram is the table's and its own mirror image"
                       : table         ? "the diagram is the table's, with its crossing signs"
                                       : "the diagram is the mirror image of the table's";
    return;
  }
  const bool table = fits(id.invariants, r, 1), mirror = fits(id.invariants, r, -1);
  if (table != mirror) {
    id.chirality = table ? Chirality::Table : Chirality::Mirror;
    const bool byJones = id.invariants.jones && r.jones && *r.jones != r.jones->mirrored();
    const std::string by = byJones ? "the Jones polynomial" : "the signature";
    id.chiralityNote = by + (table ? " is the table's" : " is the mirror image's");
    return;
  }
  id.chirality = Chirality::Undetermined;
  id.chiralityNote = "the invariants computed are the same for " + r.name + " and its mirror image" +
                     (id.invariants.jones ? "" : " (the Jones polynomial was not computed)");
}

// Names one diagram factor against the references.
FactorIdentification identifyFactor(const SignedCode& code, bool signsKnown,
                                    const std::vector<Reference>& refs, const InvariantOptions& options) {
  FactorIdentification id;
  id.code = code;
  id.invariants = computeInvariants(code, options);
  const int n = code.crossingCount();
  // The same diagram as a reference's, up to mirror image: a proof of the knot type.
  std::string classical, key;
  for (const Reference& r : refs) {
    if (r.codeCrossings != n || r.classicalKeys.empty()) continue;
    if (classical.empty()) {
      classical = canonicalKey(code, false);
      if (signsKnown) key = canonicalKey(code, true);
    }
    if (std::find(r.classicalKeys.begin(), r.classicalKeys.end(), classical) == r.classicalKeys.end())
      continue;
    id.candidates = {r.name};
    id.source = r.source;
    id.byDiagram = true;
    decideChirality(id, r, signsKnown, key);
    return id;
  }
  const KnotInvariants& f = id.invariants;
  if (!f.alexander && !f.jones) {
    // The signature alone narrows nothing down to a name.
    const bool skipped = f.jonesNote.rfind("skipped", 0) == 0 && f.alexanderNote.rfind("skipped", 0) == 0;
    id.note =
        skipped ? "the Jones and Alexander polynomials were skipped (their notes say why; --jones=force and "
                  "--invariants=force compute them)"
                : "neither the Jones polynomial (" + f.jonesNote + ") nor the Alexander polynomial (" +
                      f.alexanderNote + ") was computed";
    return id;
  }
  // The built-in table first; a user table's rows only for a knot it does not have.
  const Reference* one = nullptr;
  for (bool builtin : {true, false}) {
    for (const Reference& r : refs) {
      if ((r.source == kBuiltin) != builtin) continue;
      if (r.crossingNumber > n) continue;  // no diagram of it has as few crossings
      if (!matches(f, r)) continue;
      if (std::find(id.candidates.begin(), id.candidates.end(), r.name) != id.candidates.end()) continue;
      id.candidates.push_back(r.name);
      one = &r;
    }
    if (!id.candidates.empty()) break;
  }
  if (id.candidates.size() == 1) {
    id.source = one->source;
    decideChirality(id, *one, signsKnown, key);
    if (one->name == "unknot")
      id.note =
          "the invariants are the unknot's, but the diagram did not simplify to no crossings: not proven";
    return id;
  }
  std::string computed = std::string(f.jones ? "Jones, " : "") + (f.alexander ? "Alexander, " : "") +
                         (f.signature ? "signature, " : "");
  computed.resize(computed.size() - 2);
  if (id.candidates.empty())
    id.note = "no knot of the tables has these invariants (" + computed +
              "): not a prime knot to 10 crossings, or a composite knot whose diagram does not show it";
  else
    id.note = "the invariants computed (" + computed + ") do not tell these apart";
  return id;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : "#") + n;
  return s;
}

}  // namespace

const char* chiralityName(Chirality c) {
  switch (c) {
    case Chirality::Table:
      return "table";
    case Chirality::Mirror:
      return "mirror";
    case Chirality::Amphichiral:
      return "amphichiral";
    case Chirality::Undetermined:
      return "undetermined";
  }
  return "";
}

std::string FactorIdentification::name() const {
  if (candidates.size() != 1) return "";
  return (chirality == Chirality::Mirror ? "m" : "") + candidates.front();
}

namespace {

// The references: the unknot, the built-in table, then the user table's rows.
std::vector<Reference> references(const IdentifyOptions& options) {
  static const std::vector<Reference> builtin = builtinReferences();
  std::vector<Reference> refs = builtin;
  if (options.table) {
    std::vector<Reference> rows = tableReferences(*options.table, options.invariants);
    refs.insert(refs.end(), rows.begin(), rows.end());
  }
  return refs;
}

Result<Identification> identifyWith(const SignedCode& code, bool signsKnown, const IdentifyOptions& options,
                                    const std::vector<Reference>& refs) {
  if (auto faces = diagramFaces(code); !faces) return faces.error();
  Identification id;
  id.signsKnown = signsKnown;
  id.simplified = simplify(code, options.simplify);
  const SignedCode& simple = id.simplified.code;
  if (simple.empty()) {
    id.invariants = computeInvariants(simple, options.invariants);
    id.unknot = true;
    id.name = "unknot";
    return id;
  }
  // Each factor is named on its own; the whole knot's invariants are the sum's.
  std::vector<std::string> names;
  std::vector<KnotInvariants> summands;
  bool named = true;
  for (const SignedCode& part : diagramFactors(simple)) {
    id.factors.push_back(identifyFactor(part, signsKnown, refs, options.invariants));
    summands.push_back(id.factors.back().invariants);
    const std::string n = id.factors.back().name();
    named = named && !n.empty();
    if (n != "unknot") names.push_back(n);
  }
  id.invariants = summands.size() == 1 ? summands.front() : connectedSumInvariants(summands, options.invariants);
  if (named) id.name = names.empty() ? "unknot" : joinNames(names);
  return id;
}

}  // namespace

Result<Identification> identifyCode(const SignedCode& code, bool signsKnown, const IdentifyOptions& options) {
  if (!builtinKnots()) return builtinKnots().error();
  return identifyWith(code, signsKnown, options, references(options));
}

Result<SignedCode> signedOpenCode(const ResolvedKnot& knot, bool& signsKnown) {
  const GaussCode& open = knot.code.open;
  signsKnown = knot.diagram.has_value();
  if (!knot.diagram) return signedCodeOfOpen(open);
  auto walk = signedCodeOfPD(*knot.diagram);
  if (!walk) return walk.error();
  // The open code is the diagram's walk cut somewhere and relabelled: find where.
  const std::size_t m = walk->passes.size();
  if (m != open.size()) return Error::internal("signedOpenCode(): the diagram and the code differ in size");
  std::vector<int> signByLabel(walk->signs.size() + 1);
  for (std::size_t l = 0; l < walk->signs.size(); ++l) signByLabel[l + 1] = walk->signs[l];
  // Relabelling on the fly, a wrong cut is usually told within a few passes; a stamp per
  // cut saves clearing the relabelling.
  std::vector<int> relabel(walk->signs.size() + 1, 0), stamp(walk->signs.size() + 1, -1);
  for (std::size_t r = 0; r < m; ++r) {
    int next = 0;
    std::size_t i = 0;
    for (; i < m; ++i) {
      const Pass& p = walk->passes[(r + i) % m];
      if (stamp[p.label] != static_cast<int>(r)) {
        stamp[p.label] = static_cast<int>(r);
        relabel[p.label] = ++next;
      }
      if (relabel[p.label] != open[i].label || p.over != open[i].over) break;
    }
    if (i < m) continue;
    std::vector<Pass> rotated(m);
    for (std::size_t k = 0; k < m; ++k) rotated[k] = walk->passes[(r + k) % m];
    return normalizedSignedCode(rotated, signByLabel);
  }
  return Error::internal("signedOpenCode(): the open code is no cut of its diagram's walk");
}

Result<Identification> identifyKnot(const ResolvedKnot& knot, const IdentifyOptions& options) {
  if (!builtinKnots()) return builtinKnots().error();
  bool signsKnown = false;
  auto code = signedOpenCode(knot, signsKnown);
  if (!code) return code.error();
  const std::vector<Reference> refs = references(options);
  auto id = identifyWith(code.value(), signsKnown, options, refs);
  if (!id) return id.error();
  const std::vector<KnotUnit> units = knot.code.open.knotUnits();
  if (units.size() > 1) {
    for (const KnotUnit& u : units) {
      auto unit = identifyWith(subCode(code.value(), u.begin, u.end), signsKnown, options, refs);
      if (!unit) return unit.error();
      id->units.push_back(u);
      id->unitNames.push_back(unit->name);
    }
  }
  return id;
}

}  // namespace knot::core
