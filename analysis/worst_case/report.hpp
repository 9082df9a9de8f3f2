// The study's files: worst_case.json (format puma560-worst-case/1; no timings or thread
// count, so byte-identical for any --threads), worst_case.md (tables) and the one-screen summary.
#pragma once

#include <string>

#include "study.hpp"

namespace puma::worst_case {

std::string study_json(const StudyResult& r);
std::string study_markdown(const StudyResult& r);
std::string study_summary(const StudyResult& r);

// The verdict lines: per task and law, whether the thesis' gain meets (3.27) for every
// direction and box size on the trajectory and on the box.
std::string verdicts(const StudyResult& r);

}  // namespace puma::worst_case
