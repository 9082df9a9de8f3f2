// A deliberately broken target for the replay driver's own test (fuzz_replay.detects_escape,
// WILL_FAIL): it lets an undocumented exception escape on the input "escape", which the
// driver must report as a failure.
#include <stdexcept>
#include <string>

#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (puma::fuzz::as_text(data, size).rfind("escape", 0) == 0)
    throw std::runtime_error("not one of the parser's documented error types");
  return 0;
}
