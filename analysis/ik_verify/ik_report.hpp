// Renders a sweep (ik_sweep.hpp) as the files and the screen summary of ik_verify.
#pragma once

#include <string>

#include "ik_sweep.hpp"

namespace puma::ik_verify {

// OUT/ik_verify.json, format "puma560-ik-verify/1": settings, counts per category and per
// pose set, wrong and missing rates, worst residuals, the numeric cross-check. A function of
// the settings only (no timings, no thread count): byte-identical for any --threads.
std::string sweep_json(const SweepResult& r);

// OUT/worst_cases.csv: one row per kept pose (the defects, the other findings, then the
// largest residuals), with the generating q so that each row can be reproduced.
std::string worst_cases_csv(const SweepResult& r);

// OUT/timing.json, format "puma560-ik-verify-timing/1": wall times and throughput, which
// depend on the machine and on --threads, so they are kept out of ik_verify.json.
std::string timing_json(const SweepResult& r, int threads);

// The one-screen summary printed on stdout.
std::string summary_text(const SweepResult& r, int threads);

}  // namespace puma::ik_verify
