#pragma once
// User knot tables in KnotInfo's style: CSV or TSV files with a `name` column and a code
// column (gauss_notation, dt_notation or pd_notation). Format: docs/notation.md.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/codes/gauss_parser.hpp"
#include "core/codes/pd_code.hpp"
#include "core/base/result.hpp"

namespace knot::core {

// The kind of code a table column holds, inferred from its name.
enum class TableCodeKind {
  Gauss,  // KnotInfo's signed integers {1, -2, ...}, or the paper's or O/U notation
  DT,     // Dowker–Thistlethwaite, [4, 6, 2]
  PD,     // planar diagram, [[1,5,2,4],...]; carries the crossing signs (chirality)
};

// How to read a table.
struct KnotTableOptions {
  // Read codes from this column; empty: the first column of `preference` present.
  std::string column;
  // Code columns in order of preference. PD first: it alone fixes chirality.
  std::vector<std::string> preference = {"pd_notation", "gauss_notation", "dt_notation"};
  // Cell separator; 0: a tab if the header line has one, else a comma.
  char delimiter = 0;
};

// One knot of a table.
struct KnotTableRow {
  std::string name;
  std::size_t line = 0;                       // 1-based line of the row in the file
  ParsedCode code;                            // open string (cut before the first pass) and closed code
  std::optional<PlanarDiagram> diagram;       // for PD rows: the diagram with its crossing signs
  std::map<std::string, std::string> cells;   // every cell of the row, by column name
};

// A loaded table.
struct KnotTable {
  std::string source;                 // the file name, as given
  std::vector<std::string> columns;   // header, in file order
  std::string codeColumn;             // the column the codes were read from
  TableCodeKind kind = TableCodeKind::Gauss;
  std::vector<KnotTableRow> rows;     // in file order

  // The row named `name` (exact match), or nullptr.
  const KnotTableRow* find(std::string_view name) const;
};

// The kind of code a column holds: names containing "pd" are PD, "dt" DT, else Gauss.
TableCodeKind codeKindOfColumn(std::string_view column);

// Parses one code cell of the given kind (cut before the first pass); a PD cell also
// fills `diagram`. Errors carry the byte offset inside the cell.
Result<ParsedCode> parseTableCode(std::string_view cell, TableCodeKind kind,
                                  std::optional<PlanarDiagram>* diagram = nullptr);

// Parses table text; errors read "SOURCE:LINE:COLUMN: message".
Result<KnotTable> parseKnotTable(std::string_view text, const std::string& source,
                                 const KnotTableOptions& options = {});

// The largest table file read.
constexpr std::size_t kMaxTableBytes = 64 << 20;

// Reads and parses a table file of at most kMaxTableBytes; an input error (exit 2) if it
// cannot be read, is a folder or is larger.
Result<KnotTable> loadKnotTable(const std::string& path, const KnotTableOptions& options = {});

}  // namespace knot::core
