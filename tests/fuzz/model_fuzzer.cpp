// Fuzz target: the model data file loader, parse_model (lib/puma560/model), followed by the
// structure check kinematic_parameters() that every consumer of a --model file runs.
// Documented errors: ModelError. Anything else escaping (another exception, a crash, a
// sanitizer report) or an accepted input with a NUL byte is a bug.
#include <cstdlib>

#include "fuzz_input.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/model/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > puma::fuzz::kMaxInputBytes) return 0;
  const std::string text = puma::fuzz::as_text(data, size);
  try {
    const puma::Model model = puma::parse_model(text, "<fuzz>");
    // A NUL byte is never part of a valid file (the strict parser refuses it rather than
    // ignore the bytes after it).
    if (text.find('\0') != std::string::npos) std::abort();
    (void)puma::kinematic_parameters(model);
  } catch (const puma::ModelError&) {
  }
  return 0;
}
