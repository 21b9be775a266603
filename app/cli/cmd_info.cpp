#include <iostream>
#include <optional>

#include "app/cli/cli.hpp"
#include "app/cli/cli_args.hpp"
#include "app/exec/session.hpp"
#include "core/codes/catalog.hpp"
#include "core/base/json.hpp"

namespace knot::app {

namespace {

const char* formatName(core::CodeFormat f) {
  switch (f) {
    case core::CodeFormat::Paper: return "paper";
    case core::CodeFormat::OverUnder: return "over-under";
    case core::CodeFormat::Signed: return "signed";
    case core::CodeFormat::DT: return "dt";
    case core::CodeFormat::PD: return "pd";
  }
  return "";
}

}  // namespace

int cmdInfo(ArgList& args) {
  const bool json = args.flag("--json");
  KnotArgs knotArgs;
  std::optional<std::string> err = readKnotOptions(args, knotArgs);
  if (!err) err = readKnotPositional(args, knotArgs, "info");
  if (err) return reportUsage("info: " + *err);
  auto knot = resolveKnotArgs(knotArgs, false);
  if (!knot) return reportError(knot.error(), knotArgs.spec.text);
  const core::GaussCode& code = knot->code.open;
  const auto units = code.knotUnits();
  // The Jones polynomial: exact from a PD diagram, else up to mirror image (per knot unit).
  const auto jones = core::knotJones(knot.value());

  if (json) {
    core::Json j = core::Json::object();
    j.set("name", knot->name);
    j.set("format", formatName(knot->code.format));
    j.set("code", code.toString());
    j.set("crossings", code.crossingCount());
    core::Json ju = core::Json::array();
    for (const auto& u : units) {
      std::vector<core::Pass> p(code.passes().begin() + u.begin, code.passes().begin() + u.end);
      ju.push(core::GaussCode::fromPasses(p).value().toString());
    }
    j.set("knot_units", ju);
    j.set("closed_code", code.closure().toString(core::Notation::Signed));
    j.set("jones", jones ? core::Json(jones->polynomial.toString()) : core::Json());
    j.set("jones_exact", jones ? core::Json(jones->exact) : core::Json());
    if (!jones) j.set("jones_error", jones.error().message);
    std::cout << j.dump() << '\n';
    return kExitOk;
  }
  if (!knot->name.empty()) std::cout << "name:         " << knot->name << '\n';
  std::cout << "code:         " << code.toString() << '\n';
  std::cout << "crossings:    " << code.crossingCount() << '\n';
  std::cout << "knot units:   " << units.size() << '\n';
  for (const auto& u : units) {
    std::vector<core::Pass> p(code.passes().begin() + u.begin, code.passes().begin() + u.end);
    std::cout << "  passes " << (u.begin + 1) << ".." << u.end << ": "
              << core::GaussCode::fromPasses(p).value().toString() << '\n';
  }
  std::cout << "closed code:  " << code.closure().toString(core::Notation::Signed) << '\n';
  if (jones)
    std::cout << "jones:        " << jones->polynomial.toString()
              << (jones->exact ? "" : "   (up to mirror image: the code fixes no handedness)") << '\n';
  else
    std::cout << "jones:        none: " << jones.error().message << '\n';
  if (knot->entry && !knot->entry->note.empty()) std::cout << "note:         " << knot->entry->note << '\n';
  return kExitOk;
}

int cmdList(ArgList& args) {
  const bool json = args.flag("--json");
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
  if (table) {
    // A user table: its names, crossing numbers and codes as read.
    for (const core::KnotTableRow& r : table->rows) {
      const std::string& code = r.cells.at(table->codeColumn);
      if (json) {
        core::Json o = core::Json::object();
        o.set("name", r.name);
        o.set("crossings", r.code.open.crossingCount());
        o.set(table->codeColumn, code);
        j.push(o);
        continue;
      }
      std::cout << r.name << std::string(r.name.size() < 20 ? 20 - r.name.size() : 1, ' ')
                << r.code.open.crossingCount() << " crossings  " << code << '\n';
    }
    if (json) std::cout << j.dump() << '\n';
    return kExitOk;
  }
  for (const core::CatalogEntry& e : core::builtinCatalog()) {
    if (json) {
      core::Json o = core::Json::object();
      o.set("name", e.name);
      core::Json a = core::Json::array();
      for (const auto& x : e.aliases) a.push(x);
      o.set("aliases", a);
      o.set("code", e.code);
      o.set("description", e.description);
      j.push(o);
      continue;
    }
    std::string aliases;
    for (const auto& a : e.aliases) aliases += (aliases.empty() ? "" : ", ") + a;
    std::cout << e.name << std::string(e.name.size() < 20 ? 20 - e.name.size() : 1, ' ') << e.description;
    if (!aliases.empty()) std::cout << " (" << aliases << ")";
    std::cout << '\n';
  }
  if (json) std::cout << j.dump() << '\n';
  return kExitOk;
}

}  // namespace knot::app
