#include <iostream>
#include <optional>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/identify_report.hpp"
#include "app/exec/session.hpp"
#include "app/exec/values.hpp"
#include "core/base/json.hpp"
#include "core/codes/builtin_knots.hpp"
#include "core/codes/catalog.hpp"

namespace knot::app {

namespace {

const char* formatName(core::CodeFormat f) {
  switch (f) {
    case core::CodeFormat::Paper:
      return "paper";
    case core::CodeFormat::OverUnder:
      return "over-under";
    case core::CodeFormat::Signed:
      return "signed";
    case core::CodeFormat::DT:
      return "dt";
    case core::CodeFormat::PD:
      return "pd";
  }
  return "";
}

}  // namespace

int cmdInfo(ArgList& args) {
  const bool json = args.flag("--json");
  KnotArgs knotArgs;
  int exitCode = kExitOk;
  const std::optional<NamedKnot> named = readNamedKnot(args, "info", knotArgs, exitCode);
  if (!named) return exitCode;
  const core::ResolvedKnot& knot = named->knot;
  const core::GaussCode& code = knot.code.open;
  const auto units = code.knotUnits();
  const std::optional<core::Identification>& id = named->identification;
  // Without a diagram nothing is computed; every invariant says why.
  core::KnotInvariants none;
  if (!id) none.jonesNote = none.alexanderNote = none.signatureNote = named->error->message;
  const core::KnotInvariants& inv = id ? id->invariants : none;
  const bool signsKnown = id && id->signsKnown;

  if (json) {
    core::Json j = core::Json::object();
    j.set("name", !knot.name.empty() ? knot.name : id ? id->name : "");
    j.set("format", formatName(knot.code.format));
    j.set("code", code.toString());
    j.set("crossings", code.crossingCount());
    core::Json ju = core::Json::array();
    for (const auto& u : units) {
      std::vector<core::Pass> p(code.passes().begin() + u.begin, code.passes().begin() + u.end);
      ju.push(core::GaussCode::fromPasses(p).value().toString());
    }
    j.set("knot_units", ju);
    j.set("closed_code", code.closure().toString(core::Notation::Signed));
    addInvariantsJson(j, inv, signsKnown);
    j.set("identified", id ? identificationJson(*id) : core::Json());
    if (!id) j.set("identified_error", named->error->message);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  auto print = [](const std::string& label, const std::string& value) {
    std::cout << label << ':' << std::string(label.size() < 13 ? 13 - label.size() : 1, ' ') << value << '\n';
  };
  if (!knot.name.empty()) print("name", knot.name);
  print("code", code.toString());
  print("crossings", std::to_string(code.crossingCount()));
  print("knot units", std::to_string(units.size()));
  for (const auto& u : units) {
    std::vector<core::Pass> p(code.passes().begin() + u.begin, code.passes().begin() + u.end);
    std::cout << "  passes " << (u.begin + 1) << ".." << u.end << ": "
              << core::GaussCode::fromPasses(p).value().toString() << '\n';
  }
  print("closed code", code.closure().toString(core::Notation::Signed));
  if (id) {
    for (const auto& [label, value] : invariantLines(inv, signsKnown)) print(label, value);
    for (const auto& [label, value] : identificationLines(*id, true)) print(label, value);
  } else {
    // Nothing can be computed without a diagram: one line says why.
    print("jones", "none: " + named->error->message);
    print("identified", "none (no invariant without a diagram)");
  }
  if (knot.entry && !knot.entry->note.empty()) print("note", knot.entry->note);
  return kExitOk;
}

int cmdList(ArgList& args) {
  const bool json = args.flag("--json");
  std::optional<int> crossings;
  if (auto c = args.value("--crossings")) {
    const auto n = parseInteger(*c, 0, 1000);
    if (!n)
      return reportUsage("list: --crossings takes a crossing number (3 to 10 in the built-in table), not '" +
                         shown(*c) + "'");
    crossings = static_cast<int>(*n);
  }
  KnotArgs knotArgs;  // only --table and --column apply
  if (auto err = readKnotOptions(args, knotArgs)) return reportUsage("list: " + *err);
  if (knotArgs.spec.cut != 0) return reportUsage("list: --cut applies to a knot; list takes none");
  if (!args.positionals().empty()) return reportUsage("list takes no KNOT");
  if (!args.error().empty()) return reportUsage(args.error());
  std::shared_ptr<const core::KnotTable> table;
  if (knotArgs.table) {
    auto t = loadTable(*knotArgs.table, knotArgs.column);
    if (!t) return reportError(t.error());
    table = t.value();
  }
  core::Json j = core::Json::array();
  auto line = [](const std::string& name, const std::string& rest) {
    std::cout << name << std::string(name.size() < 20 ? 20 - name.size() : 1, ' ') << rest << '\n';
  };
  if (table) {
    // A user table: its names, crossing numbers and codes as read.
    for (const core::KnotTableRow& r : table->rows) {
      const std::string& code = r.cells.at(table->codeColumn);
      if (crossings && r.code.open.crossingCount() != *crossings) continue;
      if (json) {
        core::Json o = core::Json::object();
        o.set("name", r.name);
        o.set("crossings", r.code.open.crossingCount());
        o.set(table->codeColumn, code);
        j.push(o);
        continue;
      }
      line(r.name, std::to_string(r.code.open.crossingCount()) + " crossings  " + code);
    }
    if (json) std::cout << j.dump() << '\n';
    return kExitOk;
  }
  auto entryJson = [](const core::CatalogEntry& e) {
    core::Json o = core::Json::object();
    o.set("name", e.name);
    core::Json a = core::Json::array();
    for (const auto& x : e.aliases) a.push(x);
    o.set("aliases", a);
    o.set("code", e.code);
    o.set("description", e.description);
    o.set("catalog", true);
    return o;
  };
  auto entryLine = [&](const core::CatalogEntry& e) {
    std::string aliases;
    for (const auto& a : e.aliases) aliases += (aliases.empty() ? "" : ", ") + a;
    line(e.name, e.description + (aliases.empty() ? "" : " (" + aliases + ")"));
  };
  // The built-in table in KnotInfo's order, each knot with its catalog entry if it has
  // one; then the catalog's other entries (the paper's codes, composites).
  const auto& knots = core::builtinKnots();
  if (!knots) return reportError(knots.error());
  for (const core::TableKnot& k : *knots) {
    if (crossings && k.crossings != *crossings) continue;
    const core::CatalogEntry* e = core::findCatalogEntry(k.name);
    if (json) {
      core::Json o = e ? entryJson(*e) : core::Json::object();
      if (!e) {
        o.set("name", k.name);
        o.set("aliases", core::Json::array());
        o.set("code", k.pd.toString());
        o.set("description", "knot " + k.name);
        o.set("catalog", false);
      }
      o.set("crossings", k.crossings);
      o.set("alternating", k.alternating);
      j.push(o);
    } else if (e) {
      entryLine(*e);
    } else {
      line(k.name, "knot " + k.name);
    }
  }
  if (!crossings)
    for (const core::CatalogEntry& e : core::builtinCatalog()) {
      if (core::findBuiltinKnot(e.name)) continue;
      if (json)
        j.push(entryJson(e));
      else
        entryLine(e);
    }
  if (json) std::cout << j.dump() << '\n';
  return kExitOk;
}

}  // namespace knot::app
