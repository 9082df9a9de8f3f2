// Fuzz target: the golden-set CSV reader, parse_csv (analysis/golden_traces). A set that
// parses must survive the documented round trip: to_csv() is read back bit for bit.
// Documented errors: std::invalid_argument. Anything else escaping, a failed round trip, a
// crash or a sanitizer report is a bug.
#include <cstdlib>
#include <iostream>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "golden_set.hpp"

namespace {

// Bit for bit, except that to_csv deliberately writes -0 as 0 (golden_set.cpp g17): for the
// finite values parse_csv accepts, == is exactly that.
bool same_value(double a, double b) { return a == b; }

bool same(const puma::golden::GoldenSet& a, const puma::golden::GoldenSet& b) {
  if (a.signals != b.signals || a.status != b.status || a.rows.size() != b.rows.size() ||
      !same_value(a.end_time_s, b.end_time_s))
    return false;
  for (std::size_t r = 0; r < a.rows.size(); ++r) {
    if (a.rows[r].size() != b.rows[r].size()) return false;
    for (std::size_t c = 0; c < a.rows[r].size(); ++c)
      if (!same_value(a.rows[r][c], b.rows[r][c])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > puma::fuzz::kMaxInputBytes) return 0;
  const std::string text = puma::fuzz::as_text(data, size);
  puma::golden::GoldenSet s;
  try {
    s = puma::golden::parse_csv(text, "fuzz_set", "<fuzz>");
  } catch (const std::invalid_argument&) {
    return 0;
  }
  const std::string written = puma::golden::to_csv(s);
  const puma::golden::GoldenSet again =
      puma::golden::parse_csv(written, "fuzz_set", "<round trip>");
  if (!same(s, again)) {
    std::cerr << "golden CSV round trip changed the set; written:\n" << written << "\n";
    std::abort();
  }
  return 0;
}
