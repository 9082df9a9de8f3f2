// The whole worst-case study: for each thesis task (planar: joints 2, 3, 5; 3-D: all six),
// each position law (DNL with its scenario's K_p, K_v; passive with its Lambda, K_D), each
// box size x and each state set (trajectory samples, or the joint-limit box with rate bounds),
// the worst |f_i| of every control direction (search.hpp), confirmed by Ipopt
// (ipopt_confirm.hpp), the gain (3.27) needs for the 1 mm / 0.1 deg budgets, and the
// simulation cross-check (cross_check.hpp). Deterministic for any thread count: jobs are
// indexed, each seeded from (seed, job index), results stored by index; Ipopt runs serially.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cross_check.hpp"
#include "ipopt_confirm.hpp"
#include "search.hpp"

namespace puma::worst_case {

struct StudyOptions {
  std::string scenario_dir;  // holds the four *_case1.json files
  std::vector<double> box_percents = {10, 50, 100};
  double min_inertia_ratio = 0.1;  // alpha: A_hat >= alpha A in its weakest direction
  double sample_period_s = 0.01;   // trajectory sampling
  double rate_factor = 1.0;        // box rate bounds = factor x trajectory maxima
  int box_evaluations = 150;       // DIRECT-L evaluations per box problem (0: no box set)
  int isres_evaluations = 150;
  int polish_evaluations = 300;
  int refine = 2;  // trajectory samples given the full search
  bool simulate = true;
  double simulation_log_interval_s = 1e-3;  // the samples the cross-check's sups are taken at
  bool ipopt = true;
  int threads = 2;
  std::uint64_t seed = 1;
  double position_budget_m = 1e-3;
  double orientation_budget_rad = 0.1 * 3.14159265358979323846 / 180.0;
  std::vector<std::string> tasks = {"planar", "sphere"};
};

struct Problem {  // one (task, law, x, state set, direction)
  std::string task, law, state_set, direction_name;
  double box_percent = 0;
  int direction = 0;
  bool orientation = false;
  // Result
  StateOptimum optimum;
  double ranking_value = 0;
  std::vector<std::string> parameter_names;  // active
  bool physically_consistent = true;         // validate_physical_consistency of the estimate
  std::string consistency_message;
  IpoptConfirmation ipopt;
  double ipopt_relative_gap = 0;    // (|f_ipopt| - |f_nlopt|) / |f_nlopt|
  bool improved_by_ipopt = false;   // the certified Ipopt point replaced NLopt's
  double nlopt_worst_residual = 0;  // NLopt's f then
  double gain = 0;                  // the thesis' K_p,ii (DNL) or Lambda_ii (passive)
  double steady_error = 0;          // |f| / gain [m or rad]
  double budget = 0;                // e_imp,i
  double required_gain = 0;         // (3.27): |f| / e_imp
  bool gain_sufficient = true;
};

struct TaskInfo {
  std::string task, law, scenario;
  std::vector<int> free_joints;
  int samples = 0;
  int active_parameters = 0, zero_parameters = 0;
  Eigen::VectorXd qd_max, qdd_max, q_lower, q_upper;
  std::vector<double> gains;         // K_p (DNL) or Lambda (passive)
  std::vector<double> damping;       // K_v (DNL) or K_D (passive)
  double impulse_l1_times_gain = 1;  // Kp ||h||_1 (DNL, row 0), 1 (passive)
};

struct SimulationCheck {
  std::string task, law;
  double box_percent = 0;
  int direction = 0;
  std::string direction_name;
  CrossCheck result;
  double worst_case_bound =
      0;  // ||h||_1 |f_max| (or |f_max| / Lambda): the bound from the worst case itself
};

struct StudyResult {
  StudyOptions options;
  std::vector<TaskInfo> tasks;
  std::vector<Problem> problems;
  std::vector<SimulationCheck> simulations;
};

// Throws std::runtime_error / ScenarioError for missing scenario files.
StudyResult run_study(const StudyOptions& o, bool progress);

}  // namespace puma::worst_case
