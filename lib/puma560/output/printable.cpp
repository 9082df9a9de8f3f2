#include "puma560/output/printable.hpp"

#include <iterator>

#include <fmt/format.h>

namespace puma {

namespace {

std::string escape(std::string_view s, bool keep_newlines) {
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 || byte == 0x7f) && !(keep_newlines && c == '\n')) {
      fmt::format_to(std::back_inserter(out), "\\x{:02x}", byte);
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string printable(std::string_view s) { return escape(s, false); }

std::string printable_message(std::string_view s) { return escape(s, true); }

}  // namespace puma
