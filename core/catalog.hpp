#pragma once
// The knot catalog: named knots (standard table, aliases, the paper's worked codes) and
// user tables in KnotInfo's CSV/TSV style.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/gauss_code.hpp"
#include "core/gauss_parser.hpp"
#include "core/result.hpp"

namespace knot::core {

// One named knot.
struct CatalogEntry {
  std::string name;                  // e.g. "8_18" or "double-coin-paper"
  std::vector<std::string> aliases;  // e.g. {"double-coin", "carrick-mat"}
  std::string code;                  // the code as written (DT or Gauss), parsed on use
  std::string description;           // one line for listings
  std::string note;                  // caveats, e.g. granny/square indistinguishable
};

// Every built-in entry, in a stable order.
const std::vector<CatalogEntry>& builtinCatalog();

// Finds a built-in entry by name or alias (case-insensitive).
const CatalogEntry* findCatalogEntry(std::string_view name);

// A knot resolved from a user argument: a catalog name or a code.
struct ResolvedKnot {
  std::string name;  // catalog name, or empty for a literal code
  ParsedCode code;
  const CatalogEntry* entry = nullptr;
};

// Resolves a name or a code; `cut` applies to closed codes (see parseKnotCode).
Result<ResolvedKnot> resolveKnot(std::string_view nameOrCode, std::size_t cut = 0);

}  // namespace knot::core
