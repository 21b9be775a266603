#include <iostream>

#include "app/cli.hpp"
#include "core/catalog.hpp"
#include "core/json.hpp"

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
  std::size_t cut = 0;
  if (!readCutOption(args, cut)) return reportUsage("--cut takes a pass index (0, 1, ...)");
  auto pos = args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  if (pos.size() != 1) return reportUsage("info takes one KNOT (see 'knotbench info --help')");
  auto knot = core::resolveKnot(pos[0], cut);
  if (!knot) return reportError(knot.error(), pos[0]);
  const core::GaussCode& code = knot->code.open;
  const auto units = code.knotUnits();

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
  if (knot->entry && !knot->entry->note.empty()) std::cout << "note:         " << knot->entry->note << '\n';
  return kExitOk;
}

int cmdList(ArgList& args) {
  const bool json = args.flag("--json");
  args.positionals();
  if (!args.error().empty()) return reportUsage(args.error());
  core::Json j = core::Json::array();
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
