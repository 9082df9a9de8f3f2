// Fuzz target: the golden tolerance manifest reader, parse_manifest
// (analysis/golden_traces), and find_set on what it returns.
// Documented errors: std::invalid_argument. Anything else escaping, a crash or a sanitizer
// report is a bug.
#include <stdexcept>

#include "fuzz_input.hpp"
#include "golden_tolerance.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > puma::fuzz::kMaxInputBytes) return 0;
  const std::string text = puma::fuzz::as_text(data, size);
  try {
    const puma::golden::Manifest m = puma::golden::parse_manifest(text, "<fuzz>");
    (void)puma::golden::manifest_json(m);
    if (!m.sets.empty()) (void)puma::golden::find_set(m, m.sets.front().name);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
