#include "core/codes/catalog.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include "core/codes/builtin_knots.hpp"
#include "core/codes/signature.hpp"
#include "core/codes/signed_code.hpp"

namespace knot::core {

namespace {

// The PD code of a table knot's catalog code with the chirality the table means: the
// signs of the code's embedding, or all of them reversed, whichever gives the table's
// Jones polynomial and signature (both do for an amphichiral knot). "" if neither does,
// which the catalog test reports.
std::string chiralPD(const CatalogEntry& e, const TableKnot& k) {
  auto parsed = parseKnotCode(e.code);
  if (!parsed) return "";
  auto code = signedCodeOfOpen(parsed->open);
  if (!code) return "";
  for (const SignedCode& c : {code.value(), mirrored(code.value())}) {
    const PlanarDiagram pd = planarDiagramOf(c);
    auto v = jonesPolynomial(pd);
    auto sigma = knotSignature(c);
    if (v && sigma && v.value() == k.jones && sigma.value() == k.signature) return pd.toString();
  }
  return "";
}

}  // namespace

const std::vector<CatalogEntry>& builtinCatalog() {
  // Knot-table codes are DT codes in their usual published form, except 9_30, 9_31 and
  // 9_32, derived from their Conway notations (211,21,2; 2111112; the basic polyhedron
  // 6* with tangles 21 and 20 at adjacent vertices) as the smallest DT code of that
  // alternating diagram. The paper's worked codes are copied from the paper. The catalog
  // test checks each against the shared table by Jones polynomial, up to mirror image.
  static const char* kCompositeNote =
      "over/under codes cannot tell the granny and square knots apart: their classical codes "
      "coincide (a trefoil's code is its mirror image's, cut elsewhere); the PD code fixes the "
      "handedness of each trefoil";
  static const std::vector<CatalogEntry> entries = [] {
  std::vector<CatalogEntry> list = {
      {"3_1", {"overhand", "trefoil"}, "4 6 2", "the overhand knot (trefoil)", "", ""},
      {"4_1", {"figure-eight"}, "4 6 8 2", "the figure-eight knot", "", ""},
      {"5_1", {}, "6 8 10 2 4", "the cinquefoil, torus knot T(2,5)", "", ""},
      {"5_2", {}, "4 8 10 2 6", "the three-twist knot", "", ""},
      {"6_1", {"stevedore"}, "4 8 12 10 2 6", "the stevedore knot", "", ""},
      {"6_2", {"miller-institute"}, "4 8 10 12 2 6", "the Miller Institute knot", "", ""},
      {"6_3", {}, "4 8 10 2 12 6", "knot 6_3", "", ""},
      {"7_1", {}, "8 10 12 14 2 4 6", "the septafoil, torus knot T(2,7)", "", ""},
      {"7_2", {}, "4 10 14 12 2 8 6", "knot 7_2", "", ""},
      {"7_3", {}, "6 10 12 14 2 4 8", "knot 7_3", "", ""},
      {"7_4", {"endless"}, "6 10 12 14 4 2 8", "the endless knot", "", ""},
      {"7_5", {}, "4 10 12 14 2 8 6", "knot 7_5", "", ""},
      {"7_6", {}, "4 8 12 2 14 6 10", "knot 7_6", "", ""},
      {"7_7", {}, "4 8 10 12 2 14 6", "knot 7_7", "", ""},
      {"8_2", {}, "4 10 12 14 16 2 6 8", "knot 8_2", "", ""},
      {"8_3", {}, "6 12 10 16 14 4 2 8", "knot 8_3", "", ""},
      {"8_4", {}, "6 10 12 16 14 4 2 8", "knot 8_4", "", ""},
      {"8_5", {}, "6 8 12 2 14 16 4 10", "knot 8_5", "", ""},
      {"8_10", {}, "4 8 12 2 14 16 6 10", "knot 8_10", "", ""},
      {"8_17", {}, "6 8 12 14 4 16 2 10", "knot 8_17", "", ""},
      {"8_18", {"double-coin", "carrick-mat"}, "6 8 10 12 14 16 2 4", "the double-coin (Carrick mat) knot", "", ""},
      {"9_1", {}, "10 12 14 16 18 2 4 6 8", "torus knot T(2,9)", "", ""},
      {"9_30", {}, "4 14 10 16 12 6 18 2 8", "knot 9_30", "", ""},
      {"9_31", {}, "4 10 12 14 2 18 16 8 6", "knot 9_31", "", ""},
      {"9_32", {}, "4 8 12 14 2 16 18 10 6", "knot 9_32", "", ""},
      {"double-coin-paper", {}, "1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-",
       "the paper's double-coin code (§3.2)", "", ""},
      {"shoelace", {}, "1+ 2- 3- 4+ 5- 6- 7+ 3+ 2+ 1- 4- 5+ 6+ 7-",
       "the paper's shoelace unknot (Fig. 2a)", "its closure is the unknot: the bow is loops pulled through loops, no true knot", ""},
      // The PD codes: the classical code with signs + + + + + + (granny, two right-handed
      // trefoils) and + + + − − − (square: the second trefoil reflected in the plane).
      {"granny", {}, "1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6-", "the granny knot, 3_1 # 3_1 (two trefoils alike)",
       kCompositeNote, "[[4,2,5,1],[2,6,3,5],[6,4,7,3],[10,8,11,7],[8,12,9,11],[12,10,1,9]]"},
      {"square", {"reef"}, "1+ 2- 3+ 1- 2+ 3- 4+ 5- 6+ 4- 5+ 6-",
       "the square (reef) knot, 3_1 # mirror 3_1", kCompositeNote,
       "[[4,2,5,1],[2,6,3,5],[6,4,7,3],[10,7,11,8],[8,11,9,12],[12,9,1,10]]"},
  };
  // The table knots carry their crossing signs: the chirality of the built-in table.
  for (CatalogEntry& e : list)
    if (const TableKnot* k = findBuiltinKnot(e.name); k && e.pd.empty()) e.pd = chiralPD(e, *k);
  return list;
  }();
  return entries;
}

namespace {
std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}
// Levenshtein distance, for suggesting a name.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The catalog name or alias nearest to `name` (at most 2 edits away), or "".
std::string nearestName(std::string_view name) {
  const std::string n = lower(name);
  std::string best;
  std::size_t bestDistance = 3;
  auto consider = [&](const std::string& x) {
    // The distance is at least the difference of the lengths: a name that cannot be nearer
    // is skipped without the comparison, so a long word costs no more than its length.
    const std::size_t gap = n.size() > x.size() ? n.size() - x.size() : x.size() - n.size();
    if (gap >= bestDistance) return;
    const std::size_t d = editDistance(n, lower(x));
    if (d < bestDistance) best = x, bestDistance = d;
  };
  for (const CatalogEntry& e : builtinCatalog()) {
    consider(e.name);
    for (const std::string& x : e.aliases) consider(x);
  }
  if (builtinKnots())
    for (const TableKnot& k : *builtinKnots()) consider(k.name);
  return best;
}

std::string trimmed(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

// A catalog entry resolved at a cut.
Result<ResolvedKnot> resolveEntry(const CatalogEntry& e, std::size_t cut) {
  auto parsed = parseKnotCode(e.code, cut);
  if (!parsed) return parsed.error();
  ResolvedKnot out;
  out.name = e.name;
  out.entry = &e;
  out.code = parsed.value();
  if (!e.pd.empty()) {
    auto pd = parsePDCode(e.pd);
    if (!pd) return Error::internal("catalog entry " + e.name + ": bad PD code: " + pd.error().message);
    out.diagram = pd.value();
  }
  return out;
}

// A knot of the built-in table at a cut: its PD code, which fixes the chirality.
Result<ResolvedKnot> resolveTableKnot(const TableKnot& k, std::size_t cut) {
  auto parsed = parsedCodeOfPD(k.pd, cut);
  if (!parsed) return parsed.error();
  ResolvedKnot out;
  out.name = k.name;
  out.code = parsed.value();
  out.diagram = k.pd;
  return out;
}

// The knot of a name without '#': a catalog name or alias, a table knot, or "m" and one
// of those with crossing signs (its mirror image: the same code, every sign reversed).
// Nothing if `name` is none of these.
std::optional<Result<ResolvedKnot>> resolveSingleName(std::string_view name, std::size_t cut) {
  auto unmirrored = [cut](std::string_view n) -> std::optional<Result<ResolvedKnot>> {
    if (const CatalogEntry* e = findCatalogEntry(n)) return resolveEntry(*e, cut);
    if (const TableKnot* k = findBuiltinKnot(n)) return resolveTableKnot(*k, cut);
    return std::nullopt;
  };
  if (auto knot = unmirrored(name)) return knot;
  if (name.size() < 2 || (name[0] != 'm' && name[0] != 'M')) return std::nullopt;
  auto knot = unmirrored(name.substr(1));
  if (!knot || !knot->ok() || !knot->value().diagram) return std::nullopt;
  ResolvedKnot out = knot->value();
  auto walk = signedCodeOfPD(*out.diagram);
  if (!walk) return Result<ResolvedKnot>(walk.error());
  out.diagram = planarDiagramOf(mirrored(walk.value()));
  out.name = "m" + out.name;
  out.entry = nullptr;
  return Result<ResolvedKnot>(out);
}

// A connected sum of named knots, "3_1#4_1": the factors' codes cut before their first
// pass and joined end to end, as long knots are; with every factor's signs when each has
// them.
Result<ResolvedKnot> resolveConnectedSum(std::string_view text, std::size_t cut) {
  std::vector<std::string> names;
  for (std::size_t at = 0;;) {
    const std::size_t hash = text.find('#', at);
    names.push_back(trimmed(text.substr(at, hash == std::string_view::npos ? std::string_view::npos : hash - at)));
    if (hash == std::string_view::npos) break;
    at = hash + 1;
  }
  SignedCode sum;
  bool signsKnown = true;
  std::string name;
  for (const std::string& n : names) {
    auto factor = n.empty() ? std::nullopt : resolveSingleName(n, 0);
    if (!factor) {
      const std::string near = nearestName(n);
      return Error::input("unknown knot '" + shown(n, 40) + "' in the connected sum '" + shown(text, 60) +
                          "': not a catalog name (see 'knotbench list')" +
                          (near.empty() || n.empty() ? std::string() : "; did you mean '" + near + "'?"));
    }
    if (!factor->ok()) return factor->error();
    const ResolvedKnot& f = factor->value();
    auto code = f.diagram ? signedCodeOfPD(*f.diagram) : signedCodeOfOpen(f.code.open);
    if (!code) return code.error().prefixed("'" + n + "': ");
    if (static_cast<std::size_t>(sum.crossingCount() + code->crossingCount()) > kMaxCrossings)
      return Error::input("the connected sum '" + shown(text, 60) + "' has more than the limit of " +
                          std::to_string(kMaxCrossings) + " crossings");
    signsKnown = signsKnown && f.diagram.has_value();
    sum = connectedSum(sum, code.value());
    name += (name.empty() ? "" : "#") + f.name;
  }
  auto closed = ClosedGaussCode::fromPasses(sum.passes);
  if (!closed) return Error::internal("connected sum '" + name + "': " + closed.error().message);
  auto open = cutClosedCode(closed.value(), cut);
  if (!open) return open.error();
  ResolvedKnot out;
  out.name = name;
  out.code.format = signsKnown ? CodeFormat::PD : CodeFormat::Signed;
  out.code.closed = closed.value();
  out.code.open = open.value();
  if (signsKnown) {
    if (auto faces = diagramFaces(sum); !faces)
      return Error::internal("connected sum '" + name + "': " + faces.error().message);
    out.diagram = planarDiagramOf(sum);
  }
  return out;
}

}  // namespace

const CatalogEntry* findCatalogEntry(std::string_view name) {
  const std::string n = lower(name);
  for (const CatalogEntry& e : builtinCatalog()) {
    if (lower(e.name) == n) return &e;
    for (const std::string& a : e.aliases)
      if (lower(a) == n) return &e;
  }
  return nullptr;
}

Result<ResolvedKnot> resolveKnot(std::string_view nameOrCode, std::size_t cut) {
  if (!builtinKnots()) return builtinKnots().error();
  ResolvedKnot out;
  if (auto named = resolveSingleName(trimmed(nameOrCode), cut)) return *named;
  if (nameOrCode.find('#') != std::string_view::npos) return resolveConnectedSum(nameOrCode, cut);
  if (looksLikePDCode(nameOrCode)) {
    auto pd = parsePDCode(nameOrCode);
    if (!pd) return pd.error();
    auto parsed = parsedCodeOfPD(pd.value(), cut);
    if (!parsed) return parsed.error();
    out.code = parsed.value();
    out.diagram = pd.value();
    return out;
  }
  auto parsed = parseKnotCode(nameOrCode, cut);
  if (!parsed) {
    // A single word that is not a code is most likely a misspelt name.
    bool word = nameOrCode.find_first_of(" \t,{}[]()") == std::string_view::npos &&
                parsed.error().subject == ErrorSubject::UnknownToken;
    if (word) {
      const std::string near = nearestName(nameOrCode);
      return Error::input("unknown knot '" + shown(nameOrCode, 60) +
                          "': not a catalog name (see 'knotbench list') nor a code" +
                          (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
    }
    return parsed.error();
  }
  out.code = parsed.value();
  return out;
}

Result<ResolvedKnot> resolveKnot(std::string_view nameOrCode, std::size_t cut, const KnotTable& table) {
  const KnotTableRow* row = table.find(nameOrCode);
  if (!row) return resolveKnot(nameOrCode, cut);
  auto open = cutClosedCode(*row->code.closed, cut);
  if (!open) return open.error();
  ResolvedKnot out;
  out.name = row->name;
  out.code = row->code;
  out.code.open = open.value();
  out.diagram = row->diagram;
  return out;
}

Result<KnotJones> knotJones(const ResolvedKnot& knot) {
  KnotJones out;
  if (knot.diagram) {
    auto v = jonesPolynomial(*knot.diagram);
    if (!v) return v.error();
    out.polynomial = v.value();
    out.exact = true;
    return out;
  }
  auto v = jonesPolynomial(knot.code.open);
  if (!v) return v.error();
  out.polynomial = v.value();
  return out;
}

}  // namespace knot::core
