// Fuzz target: `puma check-dh` on an arbitrary data file: data_entries (every numeric leaf
// of the JSON) and the whole check_dh report against the built-in reference
// (lib/model_check). Documented errors: ModelError (only when the text is not JSON).
// Anything else escaping, a crash or a sanitizer report is a bug.
#include "fuzz_input.hpp"
#include "model/model.hpp"
#include "model_check/check_dh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > puma::fuzz::kMaxInputBytes) return 0;
  const std::string text = puma::fuzz::as_text(data, size);
  const puma::DataEntries& reference = puma::reference_entries();
  try {
    (void)puma::data_entries(text, "<fuzz>");
    (void)puma::check_dh(text, "<fuzz>", reference, "<reference>");
  } catch (const puma::ModelError&) {
  }
  return 0;
}
