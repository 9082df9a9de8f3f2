// The names of an inverse-kinematics result's flags and singular surfaces, as lists: what
// `puma ik --json` and the Python bindings report (inverse_kinematics.hpp defines both masks).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace puma {

// The names (ik_flag_names) of the IkFlag bits set in `flags`, lowest bit first.
std::vector<std::string> ik_flag_name_list(std::uint32_t flags);

// The IkSingularity surfaces in `mask`: "shoulder", "elbow", "wrist", in that order.
std::vector<std::string> singularity_name_list(std::uint32_t mask);

}  // namespace puma
