// The outputs of lyapunov_check: lyapunov_check.json (format puma560-lyapunov-check/1,
// byte-identical for any --threads: no timings), lyapunov_check.md, the one-screen summary, and
// the generated table of proofs/lyapunov_bounds.md (between its BEGIN/END GENERATED markers).
#pragma once

#include <string>

#include "lyapunov_check.hpp"

namespace puma::lyapunov {

std::string result_json(const Result& r);
std::string result_markdown(const Result& r);
std::string summary_text(const Result& r);
std::string bounds_table_markdown(const Result& r);

// Replaces the text between "<!-- BEGIN GENERATED -->" and "<!-- END GENERATED -->" of
// `document` by `table`; throws std::invalid_argument when the markers are missing.
std::string replace_generated_section(const std::string& document, const std::string& table);

}  // namespace puma::lyapunov
