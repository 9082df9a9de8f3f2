#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/model.hpp"
#include "support/error_message.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Replaces the first occurrence of `from` in the embedded JSON.
std::string edited_model(const std::string& from, const std::string& to) {
  std::string text(embedded_model_json());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return text;
}

// The ModelError message for a model text, or "" if it loads.
std::string load_error(const std::string& text) {
  return puma::testing::error_message<ModelError>([&] { (void)parse_model(text, "test.json"); });
}

TEST(ModelData, EmbeddedFileLoadsWithTheSpecValues) {
  const Model& m = default_model();
  EXPECT_EQ(m.joints[1].dh.alpha_prev_rad, -90 * kDeg);
  EXPECT_EQ(m.joints[1].dh.d_m, 0.2435);
  EXPECT_EQ(m.joints[2].dh.a_prev_m, 0.4318);
  EXPECT_EQ(m.joints[2].dh.d_m, -0.0934);
  EXPECT_EQ(m.joints[3].dh.a_prev_m, -0.0203);
  EXPECT_EQ(m.joints[3].dh.d_m, 0.4331);
  EXPECT_EQ(m.joints[1].link.mass_kg, 17.4);
  EXPECT_EQ(m.joints[2].link.com_m, Eigen::Vector3d(0, -0.070, 0.014));
  EXPECT_EQ(m.joints[0].link.inertia_com_kg_m2(2, 2), 0.35);
  EXPECT_EQ(m.joints[5].motor.gear_ratio, 76.686);
  EXPECT_EQ(m.joints[0].motor.inertia_kg_m2, 291e-6);
  EXPECT_EQ(m.tool_length_m, 0.0);
  EXPECT_EQ(m.gravity_m_s2, 9.81);
  for (const char* key : {"dh", "inertial", "motor", "friction", "joint_limits", "torque_limits"})
    EXPECT_FALSE(m.sources.at(key).empty()) << key;
}

TEST(ModelData, FileOnDiskEqualsTheEmbeddedCopy) {
  const Model m = load_model_file(PUMA_SOURCE_DIR "/lib/puma560/model/puma560_akb.json");
  for (int i = 0; i < kDof; ++i) {
    EXPECT_EQ(m.joints[i].dh.d_m, default_model().joints[i].dh.d_m);
    EXPECT_EQ(m.joints[i].upper_limit_rad, default_model().joints[i].upper_limit_rad);
  }
}

TEST(ModelData, MissingKeyIsNamed) {
  const std::string err = load_error(edited_model("\"mass_kg\": 17.4,", ""));
  EXPECT_NE(err.find("test.json"), std::string::npos) << err;
  EXPECT_NE(err.find("joints[1].link.mass_kg"), std::string::npos) << err;
  EXPECT_NE(err.find("missing"), std::string::npos) << err;
}

TEST(ModelData, WrongTypeIsNamed) {
  const std::string err = load_error(edited_model("\"d_m\": 0.2435", "\"d_m\": \"0.2435\""));
  EXPECT_NE(err.find("joints[1].dh.d_m"), std::string::npos) << err;
  EXPECT_NE(err.find("expected a number"), std::string::npos) << err;
}

TEST(ModelData, OutOfRangeValueIsNamedWithTheRange) {
  const std::string err = load_error(edited_model("\"mass_kg\": 17.4", "\"mass_kg\": -3"));
  EXPECT_NE(err.find("joints[1].link.mass_kg"), std::string::npos) << err;
  EXPECT_NE(err.find("[0, 500]"), std::string::npos) << err;
  EXPECT_NE(err.find("-3"), std::string::npos) << err;
  // Millimetres typed for metres.
  EXPECT_NE(load_error(edited_model("\"a_prev_m\": 0.4318", "\"a_prev_m\": 431.8"))
                .find("joints[2].dh.a_prev_m"),
            std::string::npos);
}

TEST(ModelData, NonFiniteValuesAreRejected) {
  // JSON has no NaN; an overflowing literal or a bare NaN must not slip through.
  EXPECT_NE(load_error(edited_model("\"gravity_m_s2\": 9.81", "\"gravity_m_s2\": 1e999")), "");
  EXPECT_NE(load_error(edited_model("\"gravity_m_s2\": 9.81", "\"gravity_m_s2\": NaN")), "");
}

TEST(ModelData, InvertedLimitsAreRejected) {
  const std::string err = load_error(edited_model("[-160, 160]", "[160, -160]"));
  EXPECT_NE(err.find("joints[0].limits_deg"), std::string::npos) << err;
}

TEST(ModelData, WrongJointCountIsRejected) {
  std::string text(embedded_model_json());
  const auto first = text.find("    {\n      \"name\": \"waist\"");
  const auto second = text.find("    {\n      \"name\": \"shoulder\"");
  ASSERT_NE(first, std::string::npos);
  text.erase(first, second - first);
  EXPECT_NE(load_error(text).find("exactly 6 joints"), std::string::npos) << load_error(text);
}

// Link 2's products of inertia in the data file, and a large Ixy that makes it indefinite.
const std::string kLink2Products =
    "\"xy\": 0, \"xz\": 0, \"yz\": 0}\n      },\n      \"motor\": {\"inertia_kg_m2\": 409e-6";
const std::string kLink2IndefiniteProducts =
    "\"xy\": 5, \"xz\": 0, \"yz\": 0}\n      },\n      \"motor\": {\"inertia_kg_m2\": 409e-6";

TEST(ModelData, IndefiniteInertiaIsRejected) {
  const std::string err = load_error(edited_model(kLink2Products, kLink2IndefiniteProducts));
  EXPECT_NE(err.find("positive semi-definite"), std::string::npos) << err;
}

TEST(ModelData, MalformedJsonAndMissingFileAreErrors) {
  EXPECT_NE(load_error("{\"format\": "), "");
  EXPECT_NE(load_error("[]").find("JSON object"), std::string::npos);
  EXPECT_THROW(load_model_file("/nonexistent/model.json"), ModelError);
}

TEST(ModelData, ZeroGearRatioIsRejected) {
  EXPECT_NE(
      load_error(edited_model("\"gear_ratio\": 107.815", "\"gear_ratio\": 0")).find("non-zero"),
      std::string::npos);
}

// Issue 18: a data file has one meaning. A key given twice was read as its last value (in one
// order the file passed check-dh), a key the loader does not read was ignored, and the bytes
// after a NUL were never looked at.
TEST(ModelData, AKeyGivenTwiceIsRejectedInEitherOrderNamingItsPath) {
  for (const char* twice :
       {"\"a_prev_m\": 0.4318, \"a_prev_m\": 0.5, ", "\"a_prev_m\": 0.5, \"a_prev_m\": 0.4318, "}) {
    const std::string err = load_error(edited_model("\"a_prev_m\": 0.4318, ", twice));
    EXPECT_EQ(err, "test.json: key 'joints[2].dh.a_prev_m': duplicate key") << twice;
  }
  EXPECT_EQ(load_error(edited_model("\"gravity_m_s2\": 9.81,",
                                    "\"gravity_m_s2\": 9.81, \"gravity_m_s2\": 9.81,")),
            "test.json: key 'gravity_m_s2': duplicate key");
}

TEST(ModelData, AnUnknownKeyIsRejectedAtEveryLevel) {
  struct Case {
    std::string from, to, key;
  };
  const Case cases[] = {
      {"\"gravity_m_s2\": 9.81,", "\"payload_kg\": 25, \"gravity_m_s2\": 9.81,", "payload_kg"},
      {"\"alpha_prev_deg\": -90,", "\"theta_offset_deg\": 90, \"alpha_prev_deg\": -90,",
       "joints[1].dh.theta_offset_deg"},
      {"\"torque_limit_N_m\": 89.4,", "\"torque_limit_N_m\": 89.4, \"offset\": 1,",
       "joints[2].offset"},
      {"\"mass_kg\": 17.4,", "\"mass_kg\": 17.4, \"mass_g\": 17400,", "joints[1].link.mass_g"},
      {"\"xx\": 0.13,", "\"xx\": 0.13, \"ixx\": 0.13,", "joints[1].link.inertia_com_kg_m2.ixx"},
      {"\"gear_ratio\": 107.815,", "\"gear_ratio\": 107.815, \"gear\": 1,", "joints[1].motor.gear"},
      {"\"stribeck\": {\"amplitude_N_m\": 0,", "\"stribeck\": {\"amplitude_N_m\": 0, \"v\": 1,",
       "joints[0].stribeck.v"},
      {"\"sources\": {", "\"sources\": {\"payload\": \"x\", ", "sources.payload"},
      {"\"units\": {", "\"units\": {\"time\": \"s\", ", "units.time"},
  };
  for (const Case& c : cases) {
    const std::string err = load_error(edited_model(c.from, c.to));
    EXPECT_NE(err.find("test.json: key '" + c.key + "': unknown key"), std::string::npos)
        << c.key << ": " << err;
  }
}

TEST(ModelData, AStatedUnitMustBeTheOneTheLoaderReads) {
  const std::string err = load_error(edited_model("\"length\": \"m\"", "\"length\": \"mm\""));
  EXPECT_EQ(err,
            "test.json: key 'units.length': expected \"m\" (the unit the loader reads), got "
            "\"mm\"");
  // The units are documentation: a file without them loads.
  std::string text(embedded_model_json());
  const auto from = text.find("  \"units\": {"), to = text.find("  \"sources\"");
  ASSERT_NE(from, std::string::npos);
  text.erase(from, to - from);
  EXPECT_EQ(load_error(text), "");
}

TEST(ModelData, BytesAfterANulAreNotIgnored) {
  const std::string text = std::string(embedded_model_json()) + std::string(1, '\0') + "garbage";
  EXPECT_NE(load_error(text).find("test.json: not valid JSON: a NUL byte at byte"),
            std::string::npos)
      << load_error(text);
}

TEST(ModelData, StructureOtherThanThePumaIsRejectedByTheClosedForms) {
  const Model m =
      parse_model(edited_model("\"alpha_prev_deg\": -90, \"a_prev_m\": 0, \"d_m\": 0.2435",
                               "\"alpha_prev_deg\": -80, \"a_prev_m\": 0, \"d_m\": 0.2435"),
                  "bent.json");
  try {
    kinematic_parameters(m);
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("joints[1].dh"), std::string::npos) << e.what();
  }
}

// The joint limits come from a standard-DH source (Corke's mdl_puma560, Paul's
// convention). Its convention is related to this model's by comparing forward kinematics:
// with the standard-DH table (d, a, alpha) = (0,0,90) (0,.4318,0) (.15005,.0203,-90)
// (.4318,0,90) (0,0,-90) (0,0,0), q_this = q_std + (pi, pi, pi, 0, 0, pi) gives the same
// wrist centre (within the small differences of the two parameter sets) and exactly the
// same tool axes. No joint changes sense. The pi on joint 1 is a base frame rotated by pi
// about z0 and the pi on joint 6 an x6 axis reversed (frame labels); the pi on joints 2 and
// 3 is Paul's "righty" zero against Lee's/Craig's "lefty" one. So the shoulder and elbow
// ranges shift by pi, [-45, 225] -> [-225, 45] and [-225, 45] -> [-45, 225] deg; the waist
// and flange ranges, symmetric about each convention's own zero, are kept.
Pose standard_dh_fk(const JointVector& q, Eigen::Vector3d* wrist) {
  const double d[6] = {0, 0, 0.15005, 0.4318, 0, 0};
  const double a[6] = {0, 0.4318, 0.0203, 0, 0, 0};
  const double alpha[6] = {90 * kDeg, 0, -90 * kDeg, 90 * kDeg, -90 * kDeg, 0};
  Pose X = Pose::Identity();
  for (int i = 0; i < 6; ++i) {
    X = X * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, d[i]) *
        Eigen::Translation3d(a[i], 0, 0) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
    if (i == 3) *wrist = X.translation();
  }
  return X;
}

TEST(ModelData, JointLimitsFollowFromTheStandardDhSourceByForwardKinematics) {
  const auto p = kinematic_parameters(default_model());
  const double pi = std::numbers::pi;
  const JointVector offset = (JointVector() << pi, pi, pi, 0, 0, pi).finished();
  double worst_position = 0, worst_axis = 0;
  for (const auto& q_std : testing::random_vectors(500, pi, 61)) {
    Eigen::Vector3d w_std;
    const Pose X_std = standard_dh_fk(q_std, &w_std);
    const JointVector q = q_std + offset;
    const Pose X = forward_kinematics(p, q);
    worst_position = std::max(worst_position, (wrist_centre(p, q) - w_std).norm());
    worst_axis = std::max(worst_axis, (X.linear() - X_std.linear()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_position, 2e-3);  // d4 0.4331 vs 0.4318, d3 and a3 rounding
  EXPECT_LT(worst_axis, 1e-12);
  // A joint that changed sense would break the match: negate joint 2 and see it fail.
  JointVector q_std = (JointVector() << 0.3, 0.4, -0.5, 0.2, 0.6, 0.1).finished();
  Eigen::Vector3d w_std;
  standard_dh_fk(q_std, &w_std);
  JointVector q_wrong = q_std + offset;
  q_wrong[1] = -q_std[1] + pi;
  EXPECT_GT((wrist_centre(p, q_wrong) - w_std).norm(), 0.1);
  // The ranges, mapped.
  const Model& m = default_model();
  EXPECT_DOUBLE_EQ(m.joints[1].lower_limit_rad, (-45 - 180) * kDeg);
  EXPECT_DOUBLE_EQ(m.joints[1].upper_limit_rad, (225 - 180) * kDeg);
  EXPECT_DOUBLE_EQ(m.joints[2].lower_limit_rad, (-225 + 180) * kDeg);
  EXPECT_DOUBLE_EQ(m.joints[2].upper_limit_rad, (45 + 180) * kDeg);
  // The thesis' planar task (theta1 = theta4 = theta6 = 0) and the named poses are inside.
  EXPECT_DOUBLE_EQ(m.joints[0].upper_limit_rad, 160 * kDeg);
  EXPECT_DOUBLE_EQ(m.joints[5].upper_limit_rad, 266 * kDeg);
}

TEST(ModelData, NamedPosesAreInsideTheLimits) {
  const Model& m = default_model();
  for (const JointVector& q : {qz(), qr(), qstretch()})
    EXPECT_TRUE((q.array() >= m.lower_limits_rad().array()).all() &&
                (q.array() <= m.upper_limits_rad().array()).all())
        << q.transpose();
}

}  // namespace
}  // namespace puma
