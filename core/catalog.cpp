#include "core/catalog.hpp"

#include <algorithm>
#include <cctype>

namespace knot::core {

const std::vector<CatalogEntry>& builtinCatalog() {
  static const std::vector<CatalogEntry> entries = {
      {"3_1", {"overhand", "trefoil"}, "4 6 2", "the overhand knot (trefoil)", ""},
      {"4_1", {"figure-eight"}, "4 6 8 2", "the figure-eight knot", ""},
      {"8_18", {"double-coin", "carrick-mat"}, "6 8 10 12 14 16 2 4", "the double-coin (Carrick mat) knot", ""},
      {"double-coin-paper", {}, "1+ 2- 3+ 4- 5+ 6- 2+ 7- 4+ 8- 6+ 1- 7+ 3- 8+ 5-",
       "the paper's double-coin code (§3.2)", ""},
  };
  return entries;
}

namespace {
std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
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
  ResolvedKnot out;
  if (const CatalogEntry* e = findCatalogEntry(nameOrCode)) {
    auto parsed = parseKnotCode(e->code, cut);
    if (!parsed) return parsed.error();
    out.name = e->name;
    out.entry = e;
    out.code = parsed.value();
    return out;
  }
  auto parsed = parseKnotCode(nameOrCode, cut);
  if (!parsed) {
    // A single word that is not a code is most likely a misspelt name.
    bool word = nameOrCode.find_first_of(" \t,{}[]()") == std::string_view::npos &&
                parsed.error().message.rfind("unknown token", 0) == 0;
    if (word)
      return Error::input("unknown knot '" + std::string(nameOrCode) +
                          "': not a catalog name (see 'knotbench list') nor a code");
    return parsed.error();
  }
  out.code = parsed.value();
  return out;
}

}  // namespace knot::core
