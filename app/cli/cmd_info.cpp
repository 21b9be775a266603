#include <iostream>
#include <optional>

#include "app/cli/cli.hpp"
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

// Loads the table of --table FILE [--column NAME], if given; returns an exit code on
// error, or -1 on success.
int readTable(ArgList& args, std::optional<core::KnotTable>& table) {
  auto file = args.value("--table");
  auto column = args.value("--column");
  if (!args.error().empty()) return reportUsage(args.error());
  if (!file) {
    if (column) return reportUsage("--column needs --table FILE");
    return -1;
  }
  core::KnotTableOptions options;
  if (column) options.column = *column;
  auto t = core::loadKnotTable(*file, options);
  if (!t) return reportError(t.error());
  table = std::move(t.value());
  return -1;
}

}  // namespace

int cmdInfo(ArgList& args) {
  const bool json = args.flag("--json");
  std::size_t cut = 0;
  if (!readCutOption(args, cut)) return reportUsage("--cut takes a pass index (0, 1, ...)");
  std::optional<core::KnotTable> table;
  if (int rc = readTable(args, table); rc >= 0) return rc;
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 1) return reportUsage("info takes one KNOT (see 'knotbench info --help')");
  auto knot = table ? core::resolveKnot(pos[0], cut, *table) : core::resolveKnot(pos[0], cut);
  if (!knot) return reportError(knot.error(), pos[0]);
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
  std::optional<core::KnotTable> table;
  if (int rc = readTable(args, table); rc >= 0) return rc;
  if (!args.positionals().empty()) return reportUsage("list takes no KNOT");
  if (!args.error().empty()) return reportUsage(args.error());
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
