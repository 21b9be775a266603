#include "app/exec/identify_report.hpp"

#include <iostream>
#include <limits>
#include <memory>

#include "app/exec/progress.hpp"
#include "app/exec/session.hpp"

namespace knot::app {

namespace {

// A determinant as a JSON integer, or as a string of digits past 64 bits.
core::Json bigJson(const core::BigInt& x) {
  if (x <= core::BigInt(std::numeric_limits<long long>::max())) return core::Json(static_cast<long long>(x));
  return core::Json(x.str());
}

std::string joined(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

// Codes longer than this are not printed in the text report (JSON has them all).
constexpr int kPrintedCrossings = 40;

std::string movesText(const core::Simplification& s) {
  return std::to_string(s.moves()) + " Reidemeister move" + (s.moves() == 1 ? "" : "s") + " (I " +
         std::to_string(s.moveI) + ", II " + std::to_string(s.moveII) + ", III " + std::to_string(s.moveIII) +
         ")" + (s.budgetReached ? "; the simplification stopped at its budget" : "");
}

std::string matchText(const core::FactorIdentification& f) {
  if (f.candidates.size() != 1) return "";
  const std::string& c = f.candidates.front();
  const std::string table = f.source == "built-in" ? "the built-in table" : f.source;
  if (f.byDiagram) return "its diagram is " + c + "'s in " + table + " (a proof, up to mirror image)";
  return "its invariants are " + c + "'s in " + table;
}

// One factor in a line: "3_1 (diagram; chirality table)".
std::string factorText(const core::FactorIdentification& f) {
  if (f.candidates.empty()) return "not identified: " + f.note;
  if (f.candidates.size() > 1) return "one of " + joined(f.candidates, ", ") + ": " + f.note;
  return f.name() + " (" + (f.byDiagram ? "diagram" : "invariants") + "; chirality " +
         core::chiralityName(f.chirality) + ")";
}

}  // namespace

core::Result<NamedKnot> nameKnotArgs(const KnotArgs& args, const core::InvariantOptions& invariants) {
  auto loaded = withTableLoaded(args);
  if (!loaded) return loaded.error();
  auto knot = resolveKnotArgs(loaded.value(), false);
  if (!knot) return knot.error();
  NamedKnot out;
  out.knot = std::move(knot).value();
  core::IdentifyOptions options;
  options.invariants = invariants;
  options.table = loaded->spec.table.get();
  auto id = core::identifyKnot(out.knot, options);
  if (id)
    out.identification = std::move(id).value();
  else
    out.error = id.error();
  return out;
}

core::BracketProgress terminalJonesProgress() {
  auto bar = std::make_shared<std::unique_ptr<Progress>>();
  return [bar](int done, int total) {
    if (!*bar)
      *bar = std::make_unique<Progress>(ProgressMode::Auto, std::cerr, total, "jones polynomial",
                                        ProgressClock(), -1, "crossings");
    (*bar)->frameDone(done + 1);
    if (done + 1 == total) (*bar)->finished({});
  };
}

void addInvariantsJson(core::Json& j, const core::KnotInvariants& inv, bool signsKnown) {
  j.set("jones", inv.jones ? core::Json(inv.jones->toString()) : core::Json());
  j.set("jones_exact", inv.jones ? core::Json(signsKnown) : core::Json());
  if (!inv.jones) j.set("jones_error", inv.jonesNote);
  j.set("alexander", inv.alexander ? core::Json(inv.alexander->toString()) : core::Json());
  j.set("determinant", inv.determinant ? bigJson(*inv.determinant) : core::Json());
  if (!inv.alexander) j.set("alexander_error", inv.alexanderNote);
  j.set("signature", inv.signature ? core::Json(*inv.signature) : core::Json());
  j.set("signature_exact", inv.signature ? core::Json(signsKnown) : core::Json());
  if (!inv.signature) j.set("signature_error", inv.signatureNote);
}

std::vector<std::pair<std::string, std::string>> invariantLines(const core::KnotInvariants& inv,
                                                                bool signsKnown) {
  const std::string upToMirror = signsKnown ? "" : "   (up to mirror image: the code fixes no handedness)";
  // A skipped invariant says so; one that failed reads "none: why".
  auto missing = [](const std::string& note) {
    return note.rfind("skipped", 0) == 0 ? note : "none: " + note;
  };
  std::vector<std::pair<std::string, std::string>> lines;
  lines.emplace_back("jones", inv.jones ? inv.jones->toString() + upToMirror : missing(inv.jonesNote));
  lines.emplace_back("alexander", inv.alexander ? inv.alexander->toString() : missing(inv.alexanderNote));
  if (inv.determinant) lines.emplace_back("determinant", inv.determinant->str());
  lines.emplace_back("signature", inv.signature
                                      ? std::to_string(*inv.signature) + (signsKnown ? "" : "   (up to sign)")
                                      : missing(inv.signatureNote));
  return lines;
}

core::Json identificationJson(const core::Identification& id) {
  core::Json j = core::Json::object();
  j.set("name", id.name);
  j.set("unknot", id.unknot);
  j.set("signs_known", id.signsKnown);
  core::Json s = core::Json::object();
  s.set("code", id.simplified.code.toString(core::Notation::Signed));
  s.set("crossings", id.simplified.code.crossingCount());
  s.set("moves", id.simplified.moves());
  s.set("reidemeister_1", id.simplified.moveI);
  s.set("reidemeister_2", id.simplified.moveII);
  s.set("reidemeister_3", id.simplified.moveIII);
  s.set("budget_reached", id.simplified.budgetReached);
  j.set("simplified", s);
  core::Json factors = core::Json::array();
  for (const core::FactorIdentification& f : id.factors) {
    core::Json o = core::Json::object();
    o.set("name", f.name());
    core::Json c = core::Json::array();
    for (const std::string& x : f.candidates) c.push(x);
    o.set("candidates", c);
    o.set("match", f.candidates.size() != 1 ? "none" : f.byDiagram ? "diagram" : "invariants");
    if (f.candidates.size() == 1) o.set("source", f.source);
    o.set("chirality", core::chiralityName(f.chirality));
    if (!f.chiralityNote.empty()) o.set("chirality_note", f.chiralityNote);
    if (!f.note.empty()) o.set("note", f.note);
    o.set("crossings", f.code.crossingCount());
    o.set("code", f.code.toString(core::Notation::Signed));
    addInvariantsJson(o, f.invariants, id.signsKnown);
    factors.push(o);
  }
  j.set("factors", factors);
  if (!id.units.empty()) {
    core::Json units = core::Json::array();
    for (std::size_t i = 0; i < id.units.size(); ++i) {
      core::Json u = core::Json::object();
      core::Json passes = core::Json::array();
      passes.push(static_cast<long long>(id.units[i].begin + 1));
      passes.push(static_cast<long long>(id.units[i].end));
      u.set("passes", passes);
      u.set("name", id.unitNames[i]);
      units.push(u);
    }
    j.set("units", units);
  }
  return j;
}

std::vector<std::pair<std::string, std::string>> identificationLines(const core::Identification& id,
                                                                     bool brief) {
  std::vector<std::pair<std::string, std::string>> lines;
  const std::size_t n = id.factors.size();
  std::string knot;
  if (id.unknot)
    knot = "unknot (the code simplifies to no crossings)";
  else if (!id.name.empty())
    knot = id.name + (n > 1 ? " (composite: " + std::to_string(n) + " factors)" : "");
  else if (n == 1)
    knot = factorText(id.factors.front());
  else
    knot = "not identified (" + std::to_string(n) + " factors)";
  lines.emplace_back(brief ? "identified" : "knot", knot);
  if (n == 1 && id.factors.front().candidates.size() == 1) {
    const core::FactorIdentification& f = id.factors.front();
    lines.emplace_back("chirality", std::string(core::chiralityName(f.chirality)) +
                                        (f.chiralityNote.empty() ? "" : ": " + f.chiralityNote));
    if (!brief) lines.emplace_back("match", matchText(f) + (f.note.empty() ? "" : "; " + f.note));
  }
  if (n > 1)
    for (std::size_t i = 0; i < n; ++i)
      lines.emplace_back("factor " + std::to_string(i + 1), factorText(id.factors[i]));
  if (!id.units.empty()) {
    std::vector<std::string> units;
    for (std::size_t i = 0; i < id.units.size(); ++i)
      units.push_back("passes " + std::to_string(id.units[i].begin + 1) + ".." +
                      std::to_string(id.units[i].end) + ": " +
                      (id.unitNames[i].empty() ? "not identified" : id.unitNames[i]));
    lines.emplace_back("units", joined(units, "; "));
  }
  if (brief) return lines;
  const core::SignedCode& c = id.simplified.code;
  lines.emplace_back("simplified", (c.crossingCount() <= kPrintedCrossings
                                        ? (c.empty() ? std::string("(no crossings)") : c.toString()) + ", "
                                        : std::string()) +
                                       std::to_string(c.crossingCount()) + " crossings after " +
                                       movesText(id.simplified));
  return lines;
}

}  // namespace knot::app
