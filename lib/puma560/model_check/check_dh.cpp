#include "puma560/model_check/check_dh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include <nlohmann/json.hpp>

#include "puma560/io/strict_json.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "puma560/model/model.hpp"

namespace puma {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Values: both sides are decimal literals read by the same parser, so equal entries are
// bit-identical; the tolerance only absorbs a re-typed literal (0.3e-3 vs 3e-4).
constexpr double kValueRelTolerance = 1e-12;
// Hand values are sums of 4-decimal lengths: exact to rounding (m, and unitless for R).
constexpr double kPoseTolerance = 1e-12;
// det J closed form vs numeric determinant, relative to the scale a2 r (a2 + r) (m^3); the
// same bound applies to the loci's numbers (elbow angle in rad, shoulder radius in m).
constexpr double kDetTolerance = 1e-12;
constexpr std::array<double, 2> kToolLengths_m = {0.0, 0.1};

const std::array<const char*, kDof> kJointNames = {"waist",      "shoulder",   "elbow",
                                                   "wrist_roll", "wrist_bend", "flange"};

// "joints[2].dh.a_prev_m" -> "joints[2].dh.a_prev_m (elbow)".
std::string labelled(const std::string& key) {
  if (key.rfind("joints[", 0) == 0 && key.size() > 8 && key[8] == ']') {
    const int i = key[7] - '0';
    if (i >= 0 && i < kDof) return key + " (" + kJointNames[i] + ")";
  }
  return key;
}

// JSON pointer "/joints/2/dh/a_prev_m" -> "joints[2].dh.a_prev_m".
std::string dotted_key(const std::string& pointer) {
  std::string out;
  std::size_t start = 1;
  while (start <= pointer.size()) {
    std::size_t end = pointer.find('/', start);
    if (end == std::string::npos) end = pointer.size();
    const std::string seg = pointer.substr(start, end - start);
    const bool index = !seg.empty() && std::all_of(seg.begin(), seg.end(), ::isdigit);
    if (index)
      out += "[" + seg + "]";
    else
      out += (out.empty() ? "" : ".") + seg;
    start = end + 1;
  }
  return out;
}

struct GroupBuilder {
  DhCheckGroup g;
  GroupBuilder(std::string name, std::string description, double tolerance) {
    g.name = std::move(name);
    g.description = std::move(description);
    g.tolerance = tolerance;
    g.ran = true;
  }
  // Records one comparison; `deviation` is what the tolerance applies to.
  void compare(const std::string& key, double reference, double actual, double deviation) {
    ++g.compared;
    if (!(deviation <= g.tolerance)) g.differences.push_back({key, reference, actual, ""});
    if (std::isnan(deviation))
      g.worst_deviation = kNaN;
    else if (!std::isnan(g.worst_deviation))
      g.worst_deviation = std::max(g.worst_deviation, deviation);
  }
  DhCheckGroup finish(const std::string& pass_summary) {
    g.pass = g.differences.empty();
    g.summary = g.pass ? pass_summary
                       : std::to_string(g.differences.size()) + " of " +
                             std::to_string(g.compared) + " quantities differ";
    return g;
  }
};

DhCheckGroup not_run(std::string name, std::string description, const std::string& why) {
  DhCheckGroup g;
  g.name = std::move(name);
  g.description = std::move(description);
  g.summary = "not run: " + why;
  return g;
}

const char* kValuesDescription = "every numeric entry equals the reference";
const char* kPosesDescription =
    "FK of the file's table at qz, qr, qstretch equals the hand values of the reference";
const char* kSingularDescription =
    "det J closed form equals the file's numeric det J; the file's Jacobian is singular on "
    "the reference loci";

DhCheckGroup check_values(const DataEntries& file, const DataEntries& reference) {
  GroupBuilder b("values", kValuesDescription, kValueRelTolerance);
  std::map<std::string, double> by_key;
  for (const DataEntry& e : file) by_key[e.key] = e.value;
  for (const DataEntry& r : reference) {
    const auto it = by_key.find(r.key);
    if (it == by_key.end()) {
      ++b.g.compared;
      b.g.differences.push_back({labelled(r.key), r.value, kNaN, "missing from the file"});
      continue;
    }
    const double dev = std::abs(it->second - r.value) / std::max(1.0, std::abs(r.value));
    b.compare(labelled(r.key), r.value, it->second, dev);
  }
  return b.finish("all " + std::to_string(reference.size()) + " entries equal the reference");
}

double entry(const DataEntries& entries, const std::string& key) {
  for (const DataEntry& e : entries)
    if (e.key == key) return e.value;
  throw ModelError("reference: no entry '" + key + "'");
}

// Table 1.1 lengths by name, from a set of entries.
struct ArmLengths {
  double a2, a3, d2, d3, d4;
};
ArmLengths arm_lengths(const DataEntries& e) {
  return {entry(e, "joints[2].dh.a_prev_m"), entry(e, "joints[3].dh.a_prev_m"),
          entry(e, "joints[1].dh.d_m"), entry(e, "joints[2].dh.d_m"), entry(e, "joints[3].dh.d_m")};
}

// The hand-derived poses of tests/golden/test_hand_values.cpp, from the lengths of Table 1.1
// (structure: twists 0, -90, 0, 90, -90, 90 degrees).
struct HandPose {
  const char* name;
  JointVector q;
  Eigen::Vector3d wrist_m;
  Eigen::Matrix3d R_06;
};
std::array<HandPose, 3> hand_poses(const ArmLengths& L) {
  Eigen::Matrix3d R_stretch;
  R_stretch << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  return {{{"qz", qz(), {L.a2 + L.a3, L.d2 + L.d3, L.d4}, Eigen::Matrix3d::Identity()},
           {"qr", qr(), {L.a3, L.d2 + L.d3, L.a2 + L.d4}, Eigen::Matrix3d::Identity()},
           {"qstretch", qstretch(), {L.a2 + L.d4, L.d2 + L.d3, -L.a3}, R_stretch}}};
}

DhCheckGroup check_named_poses(const Model& model, const ArmLengths& ref) {
  GroupBuilder b("named_poses", kPosesDescription, kPoseTolerance);
  static constexpr std::array<const char*, 3> kXyz = {"x", "y", "z"};
  for (const HandPose& h : hand_poses(ref)) {
    for (double l6 : kToolLengths_m) {
      const KinematicParameters p = kinematic_parameters(model, l6);
      const Eigen::Vector3d p_hand = h.wrist_m + l6 * h.R_06.col(2);
      const std::string tag = std::string(h.name) + " l6=" + (l6 == 0 ? "0" : "0.1") + " ";
      const std::array<std::pair<const char*, Pose>, 2> computed = {
          {{"DH product", forward_kinematics_dh(p, h.q)},
           {"closed form", forward_kinematics(p, h.q)}}};
      for (const auto& [how, X] : computed) {
        for (int k = 0; k < 3; ++k)
          b.compare(tag + how + " p_0E." + kXyz[k] + " (m)", p_hand[k], X.translation()[k],
                    std::abs(X.translation()[k] - p_hand[k]));
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            b.compare(
                tag + how + " R_0E(" + std::to_string(r + 1) + "," + std::to_string(c + 1) + ")",
                h.R_06(r, c), X.linear()(r, c), std::abs(X.linear()(r, c) - h.R_06(r, c)));
      }
    }
  }
  return b.finish(
      "qz, qr, qstretch (DH product and closed form, l6 = 0 and 0.1 m) equal the "
      "hand values");
}

// A fixed, platform-independent sequence of joint states (a Weyl sequence on the limits).
JointVector state(const Model& model, int n) {
  static constexpr std::array<double, kDof> kIrrational = {0.6180339887498949, 0.4142135623730951,
                                                           0.7320508075688772, 0.2360679774997897,
                                                           0.6457513110645906, 0.3166247903554};
  JointVector q;
  for (int i = 0; i < kDof; ++i) {
    const double u = std::fmod(0.5 + n * kIrrational[i], 1.0);
    const Joint& j = model.joints[i];
    q[i] = j.lower_limit_rad + u * (j.upper_limit_rad - j.lower_limit_rad);
  }
  return q;
}

DhCheckGroup check_singular_factors(const Model& model, const ArmLengths& ref) {
  GroupBuilder b("singular_factors", kSingularDescription, kDetTolerance);
  const KinematicParameters p = kinematic_parameters(model, 0.1);
  const double r = std::hypot(p.a3_m, p.d4_m);
  const double scale = std::abs(p.a2_m) * r * (std::abs(p.a2_m) + r);  // bound of |det J|, m^3
  auto numeric_det = [&](const JointVector& q) { return geometric_jacobian(p, q).determinant(); };

  // (a) The stored closed form against the determinant of the file's Jacobian.
  constexpr int kStates = 200;
  for (int n = 0; n < kStates; ++n) {
    const JointVector q = state(model, n);
    const double closed = jacobian_determinant(p, q), numeric = numeric_det(q);
    b.compare("det J closed form at state " + std::to_string(n) + " (m^3)", numeric, closed,
              std::abs(closed - numeric) / scale);
  }
  // (b) The loci the reference table predicts: the file's Jacobian must be singular there.
  const double elbow_root = std::atan2(ref.d4, ref.a3);  // d4 c3 - a3 s3 = 0
  for (int n = 0; n < 8; ++n) {
    JointVector q = state(model, 1000 + n);
    q[2] = elbow_root - (n % 2) * kPi;  // the stretched and the folded root
    b.compare("elbow locus theta3 = " + std::to_string((elbow_root - (n % 2) * kPi) / kDeg) +
                  " deg: |det J| / scale",
              0.0, numeric_det(q) / scale, std::abs(numeric_det(q)) / scale);
    // Shoulder: c2 (d4 s3 + a2 + a3 c3) + s2 (d4 c3 - a3 s3) = 0, the wrist centre on z0's
    // cylinder of radius |d2 + d3|.
    q = state(model, 2000 + n);
    const double c3 = std::cos(q[2]), s3 = std::sin(q[2]);
    q[1] = std::atan2(-(ref.d4 * s3 + ref.a2 + ref.a3 * c3), ref.d4 * c3 - ref.a3 * s3);
    b.compare("shoulder locus at state " + std::to_string(n) + ": |det J| / scale", 0.0,
              numeric_det(q) / scale, std::abs(numeric_det(q)) / scale);
    const double radius = wrist_centre(p, q).head<2>().norm();
    const double ref_radius = std::abs(ref.d2 + ref.d3);
    b.compare("shoulder locus at state " + std::to_string(n) + ": wrist centre distance to z0 (m)",
              ref_radius, radius, std::abs(radius - ref_radius));
    q = state(model, 3000 + n);
    q[4] = 0;
    b.compare("wrist locus s5 = 0 at state " + std::to_string(n) + ": |det J| / scale", 0.0,
              numeric_det(q) / scale, std::abs(numeric_det(q)) / scale);
  }
  // (c) The loci's numbers from the file's table against the reference's.
  const double file_elbow = std::atan2(p.d4_m, p.a3_m);
  b.compare("elbow singular angle atan2(d4, a3) (deg)", elbow_root / kDeg, file_elbow / kDeg,
            std::abs(file_elbow - elbow_root));
  b.compare("shoulder cylinder radius |d2 + d3| (m)", std::abs(ref.d2 + ref.d3),
            std::abs(p.shoulder_offset_m()),
            std::abs(std::abs(p.shoulder_offset_m()) - std::abs(ref.d2 + ref.d3)));
  return b.finish("closed form = numeric det J at " + std::to_string(kStates) +
                  " states; singular on the reference elbow, shoulder and wrist loci");
}

}  // namespace

bool DhCheckReport::pass() const {
  return std::all_of(groups.begin(), groups.end(),
                     [](const DhCheckGroup& g) { return g.ran && g.pass; });
}

DataEntries data_entries(std::string_view json_text, std::string_view origin) {
  // The loader's strict parser: a repeated key would make the entry ambiguous (flatten keeps
  // the last), a NUL byte would hide the rest of the file, and flatten() below recurses once
  // per nesting level (the parser refuses more than 64).
  const nlohmann::json j = io::parse_strict_json<ModelError>(json_text, std::string(origin));
  DataEntries out;
  const nlohmann::json flat = j.flatten();
  std::set<std::string> seen;
  for (const auto& [pointer, value] : flat.items()) {
    // Two entries, one spelled with '.' or '[' inside a key ("joints[1].link.mass_kg" at the
    // top level), would compare as one: the decoy hid the real entry's value.
    std::string key = dotted_key(pointer);
    if (!seen.insert(key).second)
      throw ModelError(std::string(origin) + ": key '" + key +
                       "': given twice (a key holding '.', '[' or ']' spells another entry)");
    if (value.is_number()) out.push_back({std::move(key), value.get<double>()});
  }
  return out;
}

DhCheckReport check_dh(std::string_view file_json, std::string_view file_origin,
                       const DataEntries& reference, std::string_view reference_origin) {
  DhCheckReport report;
  report.file = std::string(file_origin);
  report.reference = std::string(reference_origin);
  const DataEntries entries = data_entries(file_json, file_origin);

  DhCheckGroup file_group;
  file_group.name = "data_file";
  file_group.description =
      "the file parses, passes the loader's validation and has the PUMA 560 structure";
  file_group.ran = true;
  file_group.compared = 1;
  Model model;
  bool valid = false;
  try {
    model = parse_model(file_json, file_origin);
    // The structure the closed forms assume (twists, zero offsets) is checked when the
    // kinematic parameters are built, not by the loader.
    kinematic_parameters(model);
    valid = true;
    file_group.pass = true;
    file_group.summary = "parsed and validated";
  } catch (const ModelError& e) {
    file_group.summary = "invalid";
    file_group.differences.push_back({"validation", 0, kNaN, e.what()});
  }
  report.groups.push_back(file_group);
  report.groups.push_back(check_values(entries, reference));
  const ArmLengths ref = arm_lengths(reference);
  if (valid) {
    report.groups.push_back(check_named_poses(model, ref));
    report.groups.push_back(check_singular_factors(model, ref));
  } else {
    report.groups.push_back(not_run("named_poses", kPosesDescription, "the file is invalid"));
    report.groups.push_back(
        not_run("singular_factors", kSingularDescription, "the file is invalid"));
  }
  return report;
}

}  // namespace puma
