// The verification behind `puma verify` and `puma report`. Kinematics: model data against
// SPEC Table 1.1, FK closed form against the DH product, IK round trips, the Jacobian
// against finite differences of FK, det J closed form against the determinant of J, and
// the hand values at qz. Dynamics (verification_dynamics.cpp): A(q) SPD, RNE against its
// decomposition, A_dot against finite differences and C + C^T, skew-symmetry, the
// factorised Coriolis form, the regressor, forward against inverse dynamics, and energy
// conservation of a free-motion integration. The result is one JSON document (summary.json); the
// table and report.md are rendered from it and from nothing else.
#pragma once

#include <cstdint>

#include "json_output.hpp"
#include "puma560/model/model.hpp"

namespace puma::cli {

struct VerifySettings {
  std::uint64_t samples = 10000;  // random joint states (and IK poses); dynamics: <= 2000
  std::uint64_t seed = 1;         // mt19937_64 seed: the same states on every platform
};

// Runs every check. Throws ModelError when the model lacks the PUMA 560 structure. A model
// whose A(q) is not positive definite fails the dynamics checks (it does not throw).
Json run_verification(const Model& model, const VerifySettings& settings);

// True when every check of a run_verification() document passed.
bool all_checks_pass(const Json& summary);

// The one-screen table printed by `puma verify`.
std::string summary_table(const Json& summary);

// DIR/report.md.
std::string report_markdown(const Json& summary);

// Writes DIR/summary.json and DIR/report.md (each atomically; DIR exists). Throws
// puma::WriteError when a file cannot be written.
void write_verification_files(const Json& summary, const std::string& dir);

}  // namespace puma::cli
