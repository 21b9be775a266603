// Fuzz target: a script through the tokenizer, the parser, the evaluator and the checker
// (`knotbench check`), on any bytes. Includes are off and loops short, so that each input
// runs in milliseconds; everything else is what `check` does.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/lang/check_target.hpp"
#include "app/lang/evaluator.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace knot::app;
  CheckTarget target;
  EvalOptions options;
  options.keepGoing = true;
  options.maxIterations = 64;
  options.includes = false;
  Evaluator ev(target, options);
  ev.runSource(makeSource("fuzz.kb", std::string(reinterpret_cast<const char*>(data), size)));
  for (const Diagnostic& d : ev.diagnostics()) (void)formatDiagnostic(d);
  return 0;
}
