// Fuzz target: `puma check-dh` on an arbitrary data file: data_entries (every numeric leaf
// of the JSON) and the whole check_dh report against the built-in reference
// (lib/puma560/model_check). Documented errors: ModelError (only when the text is not JSON, or is
// ambiguous: a key given twice, a NUL byte). Anything else escaping, an accepted input with a
// NUL byte, a crash or a sanitizer report is a bug.
#include <cstdlib>

#include "fuzz_input.hpp"
#include "puma560/model/model.hpp"
#include "puma560/model_check/check_dh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > puma::fuzz::kMaxInputBytes) return 0;
  const std::string text = puma::fuzz::as_text(data, size);
  const puma::DataEntries& reference = puma::reference_entries();
  try {
    (void)puma::data_entries(text, "<fuzz>");
    if (text.find('\0') != std::string::npos) std::abort();  // never valid: see model_fuzzer
    (void)puma::check_dh(text, "<fuzz>", reference, "<reference>");
  } catch (const puma::ModelError&) {
  }
  return 0;
}
