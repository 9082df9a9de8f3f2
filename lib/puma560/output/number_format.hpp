// The number formats every output of the project shares (JSON, CSV, Markdown, text), in one
// place so a number reads the same in every file. Each is printf's conversion of the same
// name, byte for byte (C locale, "inf"/"nan" as printf spells them); tests/unit/
// test_number_format.cpp pins them against printf. Built on {fmt}, which stays a private
// dependency of the library: this header shows std::string only.
#pragma once

#include <string>

namespace puma {

// 17 significant digits, printf "%.17g": enough to read back the same double, e.g. 0.1 ->
// "0.10000000000000001". The format of every machine-readable number (JSON, CSV, golden data).
std::string round_trip(double x);

// `digits` significant digits, printf "%.<digits>g", e.g. significant(0.000123456, 3) ->
// "0.000123"; the format of measured values in tables and messages.
std::string significant(double x, int digits);

// `decimals` digits after the point, printf "%.<decimals>f", e.g. fixed(2.5, 2) -> "2.50".
std::string fixed(double x, int decimals);

// Scientific notation with `decimals` digits after the point, printf "%.<decimals>e", e.g.
// scientific(12345, 2) -> "1.23e+04".
std::string scientific(double x, int decimals);

// `x` with -0 turned into +0, for outputs that must not print "-0" (a sum that cancels, a
// product with a zero coordinate); other values, NaN included, unchanged.
constexpr double without_negative_zero(double x) noexcept { return x == 0 ? 0.0 : x; }

}  // namespace puma
