// Fuzz target: the loader of knot tables in KnotInfo's style (CSV or TSV, quoted cells,
// every code column), on any bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/codes/catalog.hpp"
#include "core/codes/knot_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using namespace knot::core;
  auto table = parseKnotTable(text, "fuzz.tsv");
  if (table && !table->rows.empty()) (void)resolveKnot(table->rows.front().name, 1, *table);
  KnotTableOptions comma;
  comma.delimiter = ',';
  (void)parseKnotTable(text, "fuzz.csv", comma);
  return 0;
}
