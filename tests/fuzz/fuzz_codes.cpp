// Fuzz target: the knot code parsers (paper, O/U, signed and DT notations, PD codes), the
// resolution of a name or code (catalog and built-in table names, mirror images,
// connected sums), and the naming of what resolves (simplification, invariants,
// identification), on any bytes. No input may crash, hang or exit; bad input is an error
// value.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/codes/catalog.hpp"
#include "core/codes/gauss_parser.hpp"
#include "core/codes/identify.hpp"
#include "core/codes/pd_code.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  using namespace knot::core;
  (void)parseGaussCode(text);
  (void)parseDTCode(text);
  (void)parsePDCode(text);
  for (std::size_t cut : {std::size_t(0), std::size_t(3), size}) {
    auto parsed = parseKnotCode(text, cut);
    if (parsed) (void)parsed->open.toString();
    auto knot = resolveKnot(text, cut);
    if (knot && cut == 0) {
      // Budgets a hundredth of the defaults', so that one input stays quick.
      IdentifyOptions options;
      options.invariants.jonesBudget = 3e6;
      options.invariants.exactBudget = 3e7;
      options.simplify.budget = 4e5;
      (void)identifyKnot(knot.value(), options);
    }
  }
  return 0;
}
