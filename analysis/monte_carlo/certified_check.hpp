// Every draw's residual against worst_case's KKT-verified local maxima (analysis/worst_case).
// What worst_case computes: for each task (planar, sphere), position law (dnl, passive), box
// level x and control direction i, the largest |f_i| it found -- f the residual model error
// injects into the closed-loop error dynamics, DNL (3.25) re-derived, passive analogue of
// (3.48)-(3.49), analysis/worst_case/residual.hpp -- over the relative parameter errors
// |delta_k| <= x/100 whose estimate keeps lambda_min(L^-1 A_hat L^-T) >= alpha
// (settings.min_inertia_ratio) and over the states of the case-1 trajectory sampled every
// settings.sample_period_s ("trajectory" state set). `problems[].ipopt.certified` says that
// Ipopt converged there and a KKT residual of the original problem is below 1e-6: a *local*
// maximum, not a global bound. A random draw's delta lies in the box of its level, so where it
// also keeps the inertia constraint its sup_t |f_i| over the same states is compared with that
// maximum: a draw above it shows the local maximum is not the global one (exit status 1).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "draws.hpp"

namespace puma::monte_carlo {

struct WorstCaseBound {
  std::string task, law, direction;  // "planar"/"sphere", "dnl"/"passive", "x_c", ...
  int percent = 0;
  double worst_residual = 0;  // |f_i| at worst_case's maximum
  bool kkt_verified = false;  // problems[].ipopt.certified
};

struct WorstCaseBounds {
  bool loaded = false;
  std::string file;  // as given
  double min_inertia_ratio = 0.1;
  double sample_period_s = 0.01;
  std::vector<WorstCaseBound> bounds;  // the "trajectory" state set only
};

// Reads worst_case.json (format puma560-worst-case/1). InputError naming the file and the key
// (also for settings.sample_period_s or settings.min_inertia_ratio not > 0).
WorstCaseBounds read_worst_case(const std::filesystem::path& file);

inline constexpr const char* kExceeds = "exceeds worst_case's KKT-verified local maximum";

// One (experiment, x, direction): the largest sup_t |f_i| / bound over the draws of the level
// whose estimate keeps the inertia constraint.
struct ResidualCheck {
  std::string experiment;
  int percent = 0;
  std::string direction;
  std::size_t draws_checked = 0;  // the level's draws, every status (delta alone decides)
  std::size_t outside_set = 0;    // of them, inertia ratio below alpha: not compared
  double bound = 0;               // worst_case's |f_i| at this level (0: none)
  bool kkt_verified = false;
  double largest_sup_residual = 0;    // over the compared draws
  double largest_ratio = 0;           // largest sup / bound (0 without a bound)
  std::uint64_t index = 0, seed = 0;  // the draw of the largest ratio (or sup)
  // "within worst_case's local maximum", kExceeds, "no KKT-verified bound at this level",
  // "no draw inside the inertia constraint", or "not checked: why".
  std::string verdict;
  bool exceeds() const noexcept { return verdict == kExceeds; }
};

// The case-1 trajectory states of every (task, law) the experiments need, built before the
// run so that a missing case-1 twin or a bad worst_case.json costs no draw. InputError naming
// the file otherwise. Without bounds (not loaded) it holds nothing and every check says
// "not checked".
class ResidualChecker {
 public:
  ResidualChecker(WorstCaseBounds bounds, const std::vector<std::string>& experiments,
                  const std::filesystem::path& scenario_dir);
  ~ResidualChecker();
  ResidualChecker(const ResidualChecker&) = delete;
  ResidualChecker& operator=(const ResidualChecker&) = delete;

  bool loaded() const noexcept { return bounds_.loaded; }
  // Deterministic: the same draws give the same checks (any order of `draws`).
  std::vector<ResidualCheck> check(const std::vector<Draw>& draws,
                                   const std::vector<int>& percents) const;

  struct TaskStates;  // the case-1 states of one (task, law), certified_check.cpp

 private:
  struct Experiment {
    std::string name;
    std::string why_not;  // non-empty: not checked
    const TaskStates* states = nullptr;
  };
  WorstCaseBounds bounds_;
  std::vector<std::unique_ptr<TaskStates>> tasks_;
  std::vector<Experiment> experiments_;
};

}  // namespace puma::monte_carlo
