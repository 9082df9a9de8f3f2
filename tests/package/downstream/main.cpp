// Downstream use of the installed puma560 library: forward kinematics and inverse dynamics
// at qz, with the embedded model and with the installed data file. Prints one quantity a
// line, "name v1 v2 ...", 17 significant digits; tests/package/downstream_test.sh checks
// the numbers against hand-derived values.
#include <cstdio>
#include <exception>

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/model/build_info.hpp"
#include "puma560/model/model.hpp"

namespace {

template <typename Vector>
void print(const char* name, const Vector& v) {
  std::printf("%s", name);
  for (Eigen::Index i = 0; i < v.size(); ++i) std::printf(" %.17g", v[i]);
  std::printf("\n");
}

}  // namespace

int main() {
  try {
    std::printf("version %s\n", puma::build_version());
    const puma::Model& embedded = puma::default_model();
    const puma::Model installed = puma::load_model_file(PUMA560_MODEL_FILE);

    const puma::KinematicParameters kp = puma::kinematic_parameters(installed);
    // p_0W at qz: (a2 + a3, d2 + d3, d4) of Table 1.1.
    print("wrist_centre_qz_m", puma::wrist_centre(kp, puma::qz()));
    // X_0E by the DH product (1.10): the same point with l6 = 0.
    print("tool_position_qz_m", puma::forward_kinematics_dh(kp, puma::qz()).translation());

    // At rest the inverse dynamics is the gravity torque g(qz) of (1.79).
    const puma::JointVector zero = puma::JointVector::Zero();
    const puma::DynamicModel dm = puma::dynamic_model(installed);
    print("inverse_dynamics_rest_qz_N_m", puma::inverse_dynamics(dm, puma::qz(), zero, zero));
    const puma::DynamicModel dm_embedded = puma::dynamic_model(embedded);
    print("inverse_dynamics_rest_qz_embedded_N_m",
          puma::inverse_dynamics(dm_embedded, puma::qz(), zero, zero));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "downstream: %s\n", e.what());
    return 1;
  }
}
