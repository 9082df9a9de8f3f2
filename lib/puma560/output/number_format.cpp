#include "puma560/output/number_format.hpp"

#include <fmt/format.h>

namespace puma {

std::string round_trip(double x) { return fmt::format("{:.17g}", x); }

std::string significant(double x, int digits) { return fmt::format("{:.{}g}", x, digits); }

std::string fixed(double x, int decimals) { return fmt::format("{:.{}f}", x, decimals); }

std::string scientific(double x, int decimals) { return fmt::format("{:.{}e}", x, decimals); }

}  // namespace puma
