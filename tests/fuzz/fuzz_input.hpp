// Shared by the fuzz targets: the libFuzzer entry point's declaration (so the replay driver
// and the targets agree on it) and a view of the input bytes as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace puma::fuzz {

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Inputs past this size are skipped: the parsers are linear, and the corpus (and the
// -max_len of the runs) stays far below; this only keeps a stray huge file from making a
// replay slow.
inline constexpr std::size_t kMaxInputBytes = 1 << 20;

}  // namespace puma::fuzz
