// The files of control_comparison: control_comparison.json (format
// puma560-control-comparison/2: settings, the tuning rule (target, rules, the tuning pose of
// each task), per task the rows in structure order with their rule, gains and metrics; no
// timings, so byte-identical for any --threads), control_comparison.md (one
// table per task, a row per structure) and the one-screen summary.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "comparison.hpp"

namespace puma::analysis {

// The statement of the rule as the files print it, and where its target comes from.
inline constexpr const char* kTuningStatement =
    "Every structure's gains give its position loop, linearised at rest at the contact pose q_c "
    "(the joint reference at the planned contact), the closed-loop modes of the thesis' DNL "
    "loop, with the inertia the structure's loop sees: 1 (model-based laws), A_hat(q_c) "
    "(joint-space laws), Lambda_c(q_c) (Cartesian laws); force loops keep the thesis' K_f, "
    "K_fv, K_fi (proofs/chapter2_structures.md section 6).";
inline constexpr const char* kTargetSource =
    "thesis DNL K_p = 25000, K_v = 158: omega_n = sqrt(K_p), zeta = K_v / (2 omega_n)";

std::string comparison_json(const ComparisonSettings& s, const std::vector<StructureRow>& rows,
                            const std::vector<std::pair<std::string, TuningPose>>& tuning_poses);
std::string comparison_markdown(const ComparisonSettings& s, const std::vector<StructureRow>& rows);
std::string comparison_summary(const std::vector<StructureRow>& rows);

}  // namespace puma::analysis
