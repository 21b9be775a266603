#pragma once
// The knot catalog: named knots (standard table, aliases, the paper's worked codes), the
// names of the built-in table, mirror images and connected sums, and user tables in
// KnotInfo's CSV/TSV style.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/codes/gauss_code.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/codes/jones.hpp"
#include "core/codes/knot_table.hpp"
#include "core/codes/pd_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// One named knot.
struct CatalogEntry {
  std::string name;                  // e.g. "8_18" or "double-coin-paper"
  std::vector<std::string> aliases;  // e.g. {"double-coin", "carrick-mat"}
  std::string code;                  // the code as written (DT or Gauss), parsed on use
  std::string description;           // one line for listings
  std::string note;                  // caveats, e.g. granny/square indistinguishable
  std::string pd;                    // PD code fixing the chirality ("" if none; set for table knots)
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
  // The diagram with its crossing signs, for a PD code or an entry with one.
  std::optional<PlanarDiagram> diagram;
};

// Resolves a name or a code; `cut` applies to closed codes (see parseKnotCode). Names: a
// catalog name or alias, a knot of the built-in table (builtin_knots.hpp: its PD code), "m"
// and one of those with crossing signs for its mirror image (the same code, every sign
// reversed), names joined by '#' for their connected sum (the codes joined end to end).
// Codes: any notation of parseKnotCode, or a PD code.
Result<ResolvedKnot> resolveKnot(std::string_view nameOrCode, std::size_t cut = 0);

// Resolves a name of a user table's row first, then as above.
Result<ResolvedKnot> resolveKnot(std::string_view nameOrCode, std::size_t cut, const KnotTable& table);

// The Jones polynomial of a resolved knot.
struct KnotJones {
  LaurentPolynomial polynomial;
  // true: computed from a PD diagram, exact; false: from the Gauss code's planar
  // embedding, which fixes it only up to the mirror image of each knot unit.
  bool exact = false;
};

// The Jones polynomial of the closure: from the diagram if there is one, else from the
// code (Error::input if the code has no planar diagram).
Result<KnotJones> knotJones(const ResolvedKnot& knot);

}  // namespace knot::core
