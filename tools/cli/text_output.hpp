// Readable tables for the commands' default (non-JSON) output. Every number has the 17
// significant digits of the JSON output (README: "numbers are printed with 17 significant
// digits"), so a value read off a table is the double that was computed, at any magnitude.
#pragma once

#include <Eigen/Core>
#include <string>

namespace puma::cli {

// The widest number(): sign, 17 digits, the point and a three-digit exponent.
inline constexpr int kNumberWidth = 24;

// %+.17g: "+0.41149999999999998", "-1e+200", "+5.0000000000000001e-13"; -0 as "+0"; NaN and
// infinities as "nan", "+inf", "-inf".
std::string number(double x);
// number() of each entry of v, each but the last left-aligned in kNumberWidth characters,
// separated by a space: the rows of a matrix line up.
std::string number_row(const Eigen::Ref<const Eigen::VectorXd>& v);

}  // namespace puma::cli
