// Fuzz target: the REPL's assembly of entries from lines (EntryAssembler), on any bytes
// split at newlines, and the whole text through needsMoreInput.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/lang/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace knot::app;
  const std::string text(reinterpret_cast<const char*>(data), size);
  EntryAssembler a;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t nl = text.find('\n', start);
    a.add(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (a.complete()) {
      try {
        (void)parseScript(makeSource("<repl>", a.text()));
      } catch (const ScriptError&) {
      }
      a = EntryAssembler();
    }
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  (void)needsMoreInput(text);
  return 0;
}
