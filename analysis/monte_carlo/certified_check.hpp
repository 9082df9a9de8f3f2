// The worst draws against worst_case's certified bounds (analysis/worst_case). What
// worst_case certifies: for each task (planar, sphere), position law (dnl, passive), box
// level x and control direction i, the largest |f_i| -- the residual model error injects into
// the closed-loop error dynamics, DNL (3.25) re-derived, passive analogue of (3.48)-(3.49),
// analysis/worst_case/residual.hpp -- over every relative parameter error |delta_k| <= x/100
// whose estimate keeps lambda_min(L^-1 A_hat L^-T) >= alpha (settings.min_inertia_ratio) and
// over the states of the case-1 trajectory sampled every settings.sample_period_s ("trajectory"
// state set), an NLopt maximum that Ipopt confirmed with a KKT certificate
// (problems[].ipopt.certified). A random draw's delta lies in that box, so, where it also keeps
// the inertia constraint, its own sup_t |f_i| over the same states must not exceed a certified
// maximum: a draw above one is a counterexample to the certificate (exit status 1).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "draws.hpp"

namespace puma::monte_carlo {

struct CertifiedBound {
  std::string task, law, direction;  // "planar"/"sphere", "dnl"/"passive", "x_c", ...
  int percent = 0;
  int direction_index = 0;
  double worst_residual = 0;  // |f_i| at the worst case
  bool certified = false;     // Ipopt's KKT certificate
};

struct WorstCaseBounds {
  bool loaded = false;
  std::string file;  // as given
  double min_inertia_ratio = 0.1;
  double sample_period_s = 0.01;
  std::vector<CertifiedBound> bounds;  // the "trajectory" state set only
};

// Reads worst_case.json (format puma560-worst-case/1). InputError naming the file and the key.
WorstCaseBounds read_worst_case(const std::filesystem::path& file);

struct DirectionCheck {
  std::string direction;
  double sup_residual = 0;  // the draw's sup_t |f_i| over the trajectory states
  double bound = 0;         // worst_case's worst |f_i| at this level
  bool certified = false;
  bool within = true;  // sup_residual <= bound (1 + 1e-9)
};

struct DrawCheck {
  std::string experiment;
  int percent = 0;
  std::string worst_by;  // the metric the draw is the largest of
  double metric = 0;
  std::uint64_t index = 0, seed = 0;
  // "within the certified bounds", "violates a certified bound", "outside the certified set
  // (inertia ratio below alpha)", "no certified bound at this level", or "not checked: why".
  std::string verdict;
  double min_inertia_ratio = 0;  // over the trajectory states
  std::vector<DirectionCheck> directions;
  bool violates() const noexcept { return verdict == "violates a certified bound"; }
};

// The residual check of each worst draw (per experiment and x, the draw of largest settled
// force RMS error and the one of largest peak torque ratio, among the completed draws).
// `scenario_dir` holds the experiments and their case-1 twins (<task>_<law>_case1.json, the
// states worst_case searched). Deterministic (same draws, same checks).
std::vector<DrawCheck> check_worst_draws(const std::vector<Draw>& draws,
                                         const std::vector<std::string>& experiments,
                                         const std::vector<int>& percents,
                                         const WorstCaseBounds& bounds,
                                         const std::filesystem::path& scenario_dir);

}  // namespace puma::monte_carlo
