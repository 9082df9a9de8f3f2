// puma560.Model.ik: the analytic inverse kinematics (1.19)-(1.59), all eight solutions with
// their branch labels, flags and residuals, and the pose's status: the library's result as it
// is, with the names `puma ik --json` prints.
#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "puma560/kinematics/ik_names.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"

namespace puma::python {

namespace {

constexpr int kMaxSolutions = 8;

// The labels of a branch, indexed as branch_code() numbers them.
std::vector<std::string> branch_names() {
  std::vector<std::string> names;
  for (int code = 0; code < kMaxSolutions; ++code)
    names.push_back(to_string(IkBranch{.shoulder = static_cast<Shoulder>(code >> 2),
                                       .elbow = static_cast<Elbow>((code >> 1) & 1),
                                       .wrist = static_cast<Wrist>(code & 1)}));
  names.emplace_back("");  // an unused slot of a batch
  return names;
}

int branch_code(const IkBranch& b) {
  return (static_cast<int>(b.shoulder) << 2) | (static_cast<int>(b.elbow) << 1) |
         static_cast<int>(b.wrist);
}

std::vector<std::string> status_names() {
  std::vector<std::string> names;
  for (IkStatus s : {IkStatus::regular, IkStatus::singular, IkStatus::unreachable_shoulder,
                     IkStatus::unreachable_elbow, IkStatus::outside_joint_limits})
    names.push_back(to_string(s));
  return names;
}

IkOptions options_from(bool limits, const std::string& seed_metric) {
  IkOptions o;
  o.apply_joint_limits = limits;
  if (seed_metric == "l2")
    o.seed_distance = SeedDistance::l2;
  else if (seed_metric == "linf")
    o.seed_distance = SeedDistance::linf;
  else
    throw py::value_error("seed_metric must be 'l2' or 'linf', got '" + seed_metric + "'");
  return o;
}

// One pose's solutions, each row of every array one pose.
struct IkBatchResult {
  py::array status, branch;  // str (N,), str (N, 8)
  py::array_t<std::uint8_t> status_code;
  py::array_t<std::uint32_t> singularities, flags;  // (N,) IkSingularity bits, (N, 8) IkFlag bits
  py::array_t<std::int32_t> count, rejected_by_limits;
  py::array_t<bool> valid;                                                // (N, 8): slot k < count
  py::array_t<double> q, residual, position_error_m, rotation_error_rad;  // (N, 8, 6), (N, 8)
};

py::array names_of(const std::vector<std::string>& names, const py::array& codes) {
  return py::module_::import("numpy").attr("array")(names).attr("take")(codes);
}

// Raw views of a batch result's per-solution arrays, taken while the GIL is held.
struct SolutionSlots {
  double *q, *residual, *position_error_m, *rotation_error_rad;
  std::uint32_t* flags;
  bool* valid;
  std::uint8_t* branch;

  void store(const IkResult& r, py::ssize_t i) const {
    for (int k = 0; k < r.count; ++k) {
      const IkSolution& s = r.solutions[k];
      const py::ssize_t slot = i * kMaxSolutions + k;
      for (int j = 0; j < kDof; ++j) q[slot * kDof + j] = s.q_rad[j];
      branch[slot] = static_cast<std::uint8_t>(branch_code(s.branch));
      flags[slot] = s.flags;
      valid[slot] = true;
      residual[slot] = s.residual();
      position_error_m[slot] = s.position_error_m;
      rotation_error_rad[slot] = s.rotation_error_rad;
    }
  }
};

IkBatchResult ik_batch(const KinematicParameters& p, const Stack& T, const IkOptions& base,
                       const std::optional<Stack>& seed) {
  const py::ssize_t n = T.count;
  std::vector<Pose> poses(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) poses[i] = pose_at(T, i, "T");
  IkBatchResult out{.status = py::array(),
                    .branch = py::array(),
                    .status_code = py::array_t<std::uint8_t>(n),
                    .singularities = py::array_t<std::uint32_t>(n),
                    .flags = py::array_t<std::uint32_t>({n, py::ssize_t{kMaxSolutions}}),
                    .count = py::array_t<std::int32_t>(n),
                    .rejected_by_limits = py::array_t<std::int32_t>(n),
                    .valid = py::array_t<bool>({n, py::ssize_t{kMaxSolutions}}),
                    .q = py::array_t<double>({n, py::ssize_t{kMaxSolutions}, py::ssize_t{kDof}}),
                    .residual = py::array_t<double>({n, py::ssize_t{kMaxSolutions}}),
                    .position_error_m = py::array_t<double>({n, py::ssize_t{kMaxSolutions}}),
                    .rotation_error_rad = py::array_t<double>({n, py::ssize_t{kMaxSolutions}})};
  for (py::array* a :
       std::initializer_list<py::array*>{&out.flags, &out.valid, &out.q, &out.residual,
                                         &out.position_error_m, &out.rotation_error_rad})
    std::memset(a->mutable_data(), 0, static_cast<std::size_t>(a->nbytes()));
  py::array_t<std::uint8_t> branch({n, py::ssize_t{kMaxSolutions}});
  std::uint8_t* branch_data = branch.mutable_data();
  std::fill(branch_data, branch_data + branch.size(), std::uint8_t{kMaxSolutions});
  const SolutionSlots slots{.q = out.q.mutable_data(),
                            .residual = out.residual.mutable_data(),
                            .position_error_m = out.position_error_m.mutable_data(),
                            .rotation_error_rad = out.rotation_error_rad.mutable_data(),
                            .flags = out.flags.mutable_data(),
                            .valid = out.valid.mutable_data(),
                            .branch = branch_data};
  auto status = out.status_code.mutable_unchecked<1>();
  auto sing = out.singularities.mutable_unchecked<1>();
  auto count = out.count.mutable_unchecked<1>();
  auto rejected = out.rejected_by_limits.mutable_unchecked<1>();
  std::string bad_pose;  // the first pose the solver refuses (rotation), with its index
  {
    py::gil_scoped_release release;
    IkOptions o = base;
    for (py::ssize_t i = 0; i < n; ++i) {
      if (seed) o.seed_rad = joint_vector_at(*seed, seed->batched ? i : 0);
      IkResult r;
      try {
        r = inverse_kinematics(p, poses[i], o);
      } catch (const std::invalid_argument& e) {
        bad_pose = "T[" + std::to_string(i) + "]: " + e.what();
        break;
      }
      status(i) = static_cast<std::uint8_t>(r.status);
      sing(i) = r.singularities;
      count(i) = r.count;
      rejected(i) = r.rejected_by_limits;
      slots.store(r, i);
    }
  }
  if (!bad_pose.empty()) throw py::value_error(bad_pose);
  out.status = names_of(status_names(), out.status_code);
  out.branch = names_of(branch_names(), branch);
  return out;
}

py::object ik(const ModelHandle& h, const py::object& T_obj, bool limits,
              const py::object& seed_obj, const std::string& seed_metric) {
  const Stack T = pose_stack(T_obj, "T");
  IkOptions o = options_from(limits, seed_metric);
  std::optional<Stack> seed;
  if (!seed_obj.is_none()) {
    seed = joint_stack(seed_obj, "seed");
    if (seed->batched) require_same_count(T, "T", *seed, "seed");
    for (py::ssize_t i = 0; i < seed->count; ++i) validate_seed(joint_vector_at(*seed, i));
  }
  if (T.batched) return py::cast(ik_batch(h.kinematics, T, o, seed));
  if (seed) o.seed_rad = joint_vector_at(*seed, 0);
  const Pose X = pose_at(T, 0, "T");
  IkResult r;
  {
    py::gil_scoped_release release;
    r = inverse_kinematics(h.kinematics, X, o);  // ValueError for a non-orthonormal rotation
  }
  return py::cast(r);
}

py::array_t<double> joint_array(const JointVector& v) {
  py::array_t<double> a(kDof);
  for (int i = 0; i < kDof; ++i) a.mutable_at(i) = v[i];
  return a;
}

void bind_solution(py::module_& m) {
  py::class_<IkSolution>(m, "IkSolution", "One solution of the inverse kinematics.")
      .def_property_readonly(
          "q", [](const IkSolution& s) { return joint_array(s.q_rad); },
          "Joint angles [rad], (6,).")
      .def_property_readonly(
          "branch", [](const IkSolution& s) { return to_string(s.branch); },
          "'shoulder/elbow/wrist', e.g. 'left/up/no_flip' (geometric meaning: "
          "lib/puma560/kinematics/inverse_kinematics.hpp).")
      .def_property_readonly(
          "flags", [](const IkSolution& s) { return ik_flag_name_list(s.flags); },
          "Names of the flags set: shoulder_singular, elbow_singular, wrist_singular, "
          "one_parameter_family, aliased, within_limits (as `puma ik --json`).")
      .def_property_readonly("flags_mask", [](const IkSolution& s) { return s.flags; })
      .def_property_readonly("residual", &IkSolution::residual,
                             "max(position_error_m, rotation_error_rad): the FK residual.")
      .def_readonly("position_error_m", &IkSolution::position_error_m, "|p_FK(q) - p_desired| [m].")
      .def_readonly("rotation_error_rad", &IkSolution::rotation_error_rad,
                    "Angle of R_desired^T R_FK(q) [rad].")
      .def("__repr__", [](const IkSolution& s) {
        return "IkSolution(branch='" + to_string(s.branch) +
               "', residual=" + py::repr(py::float_(s.residual())).cast<std::string>() + ")";
      });
}

void bind_results(py::module_& m) {
  bind_solution(m);
  py::class_<IkResult>(m, "IkResult", "The inverse kinematics of one pose.")
      .def_property_readonly(
          "status", [](const IkResult& r) { return to_string(r.status); },
          "'regular', 'singular', 'unreachable_shoulder', 'unreachable_elbow' or "
          "'outside_joint_limits' (never NaN: an unreachable pose has no solutions).")
      .def_property_readonly(
          "singularities", [](const IkResult& r) { return singularity_name_list(r.singularities); },
          "Those of 'shoulder', 'elbow', 'wrist' the pose is at.")
      .def_property_readonly(
          "solutions",
          [](const IkResult& r) {
            return std::vector<IkSolution>(r.solutions.begin(), r.solutions.begin() + r.count);
          },
          "The solutions (up to 8), ordered by distance to the seed when one is given.")
      .def_readonly("rejected_by_limits", &IkResult::rejected_by_limits)
      .def_property_readonly("infinitely_many", &IkResult::infinitely_many,
                             "True when the solutions are representatives of a continuum.")
      .def("__len__", [](const IkResult& r) { return r.count; })
      .def("__repr__", [](const IkResult& r) {
        return "IkResult(status='" + to_string(r.status) +
               "', solutions=" + std::to_string(r.count) + ")";
      });
  py::class_<IkBatchResult>(m, "IkBatchResult", R"(The inverse kinematics of N poses, one row each:
up to 8 solutions per pose in slots 0..count-1 (unused slots: valid False, q and residuals 0,
branch '').)")
      .def_readonly("status", &IkBatchResult::status, "(N,) str, as IkResult.status.")
      .def_readonly("status_code", &IkBatchResult::status_code, "(N,) uint8, index in IK_STATUSES.")
      .def_readonly("singularities", &IkBatchResult::singularities,
                    "(N,) uint32: bits SINGULAR_SHOULDER, SINGULAR_ELBOW, SINGULAR_WRIST.")
      .def_readonly("count", &IkBatchResult::count, "(N,) int32: number of solutions.")
      .def_readonly("rejected_by_limits", &IkBatchResult::rejected_by_limits)
      .def_readonly("valid", &IkBatchResult::valid, "(N, 8) bool.")
      .def_readonly("q", &IkBatchResult::q, "(N, 8, 6) joint angles [rad].")
      .def_readonly("branch", &IkBatchResult::branch, "(N, 8) str, e.g. 'left/up/no_flip'.")
      .def_readonly("flags", &IkBatchResult::flags, "(N, 8) uint32: bit k is IK_FLAG_NAMES[k].")
      .def_readonly("residual", &IkBatchResult::residual, "(N, 8) FK residuals.")
      .def_readonly("position_error_m", &IkBatchResult::position_error_m)
      .def_readonly("rotation_error_rad", &IkBatchResult::rotation_error_rad)
      .def("__len__", [](const IkBatchResult& r) { return r.count.size(); });
}

}  // namespace

void bind_ik(py::module_& m, py::class_<ModelHandle>& model) {
  bind_results(m);
  model.def("ik", &ik, py::arg("T"), py::kw_only(), py::arg("limits") = false,
            py::arg("seed") = py::none(), py::arg("seed_metric") = "l2",
            R"(Analytic inverse kinematics (1.19)-(1.59): every solution of X_0E(q) = T.

T: the desired pose of the tool frame E in the base frame 0, a 4x4 homogeneous transform
(position in m; the rotation orthonormal with det +1 within 1e-9, else ValueError), or a
batch (N, 4, 4) -> IkBatchResult (computed in C++ with the GIL released).
limits: keep only solutions inside the joint limits (each joint shifted by a multiple of
2 pi into them), as `puma ik --limits`.
seed: joint angles [rad] (6,) (or (N, 6) for a batch): order the solutions by distance to
it, take the 2 pi alias nearest it, and theta4 from it at a wrist singularity.
seed_metric: 'l2' or 'linf', the distance used with the seed.)");
  std::vector<std::string> flags;
  for (const char* f : ik_flag_names()) flags.emplace_back(f);
  m.attr("IK_FLAG_NAMES") = flags;
  m.attr("IK_STATUSES") = status_names();
  m.attr("SINGULAR_SHOULDER") = static_cast<std::uint32_t>(kSingularShoulder);
  m.attr("SINGULAR_ELBOW") = static_cast<std::uint32_t>(kSingularElbow);
  m.attr("SINGULAR_WRIST") = static_cast<std::uint32_t>(kSingularWrist);
}

}  // namespace puma::python
