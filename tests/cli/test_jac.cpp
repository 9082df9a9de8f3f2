// `puma jac`: the printed J, its determinant and measures, and the frame/point options.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "run_puma.hpp"

namespace puma_cli_test {
namespace {

// Not puma::Matrix6 (puma560/model/types.hpp): these tests do not use the library.
using Matrix6 = Eigen::Matrix<double, 6, 6>;

Outcome jac(const std::vector<std::string>& args) { return run_puma_command("jac", args); }

const std::vector<double> kQ = {0.3, -0.7, 1.1, 0.4, -0.9, 2.0};

TEST(JacCommand, DetMatchesTheDeterminantOfThePrintedJ) {
  for (const std::vector<double>& q : random_configurations(3, 11))
    for (const char* frame : {"base", "tool"})
      for (const char* point : {"tool", "wrist"}) {
        const Outcome r =
            jac({"--q", join17(q), "--frame", frame, "--point", point, "--tool", "0.2", "--json"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const nlohmann::json j = r.json();
        const double det = matrix6(j["J"]).determinant();
        const double scale = std::max(std::abs(det), 1e-3);
        EXPECT_NEAR(j["det"].get<double>(), det, 1e-13 * scale) << frame << " " << point;
        EXPECT_NEAR(j["det_closed_form"].get<double>(), det, 1e-9 * scale) << frame << " " << point;
      }
}

TEST(JacCommand, SigmaMinAndManipulabilityAreThoseOfThePrintedJ) {
  const Outcome r = jac({"--q", join17(kQ), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = r.json();
  const Matrix6 J = matrix6(j["J"]);
  const Eigen::JacobiSVD<Matrix6> svd(J);
  const auto& s = svd.singularValues();
  EXPECT_NEAR(j["sigma_min"].get<double>(), s.minCoeff(), 1e-12);
  EXPECT_NEAR(j["manipulability"].get<double>(), std::abs(J.determinant()), 1e-12);
  EXPECT_NEAR(j["condition_number"].get<double>(), s.maxCoeff() / s.minCoeff(), 1e-9);
}

TEST(JacCommand, AtQzTheWristIsSingular) {
  const Outcome r = jac({"--q", "0 0 0 0 0 0", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(std::abs(r.json()["det"].get<double>()), 1e-15);
  EXPECT_LT(std::abs(r.json()["det_closed_form"].get<double>()), 1e-15);
  EXPECT_LT(r.json()["sigma_min"].get<double>(), 1e-12);
}

TEST(JacCommand, ToolFrameIsTheBaseFrameJacobianRotatedIntoE) {
  const Outcome base = jac({"--q", join17(kQ), "--tool", "0.1", "--json"});
  const Outcome tool = jac({"--q", join17(kQ), "--tool", "0.1", "--frame", "tool", "--json"});
  const Outcome fk = run_puma({"fk", "--q", join17(kQ), "--tool", "0.1", "--json"});
  ASSERT_EQ(tool.exit_code, 0) << tool.err;
  const std::vector<double> T = numbers(fk.json()["T"]);
  Eigen::Matrix3d R;
  R << T[0], T[1], T[2], T[4], T[5], T[6], T[8], T[9], T[10];
  Matrix6 rot = Matrix6::Zero();
  rot.topLeftCorner<3, 3>() = R.transpose();
  rot.bottomRightCorner<3, 3>() = R.transpose();
  EXPECT_LT((rot * matrix6(base.json()["J"]) - matrix6(tool.json()["J"])).cwiseAbs().maxCoeff(),
            1e-14);
}

TEST(JacCommand, ToolPointVelocityIsWristVelocityPlusOmegaCrossTheOffset) {
  const Outcome wrist = jac({"--q", join17(kQ), "--tool", "0.15", "--point", "wrist", "--json"});
  const Outcome tool = jac({"--q", join17(kQ), "--tool", "0.15", "--json"});
  const Outcome fk_w = run_puma({"fk", "--q", join17(kQ), "--json"});  // l6 = 0: the wrist centre
  const Outcome fk_e = run_puma({"fk", "--q", join17(kQ), "--tool", "0.15", "--json"});
  ASSERT_EQ(wrist.exit_code, 0) << wrist.err;
  const std::vector<double> pw = numbers(fk_w.json()["position"]);
  const std::vector<double> pe = numbers(fk_e.json()["position"]);
  const Eigen::Vector3d offset(pe[0] - pw[0], pe[1] - pw[1], pe[2] - pw[2]);
  EXPECT_NEAR(offset.norm(), 0.15, 1e-12);
  const Matrix6 Jw = matrix6(wrist.json()["J"]), Je = matrix6(tool.json()["J"]);
  for (int c = 0; c < 6; ++c) {
    const Eigen::Vector3d w = Jw.block<3, 1>(3, c);
    const Eigen::Vector3d expected = Jw.block<3, 1>(0, c) + w.cross(offset);
    EXPECT_LT((Je.block<3, 1>(0, c) - expected).cwiseAbs().maxCoeff(), 1e-14) << c;
    EXPECT_TRUE((Je.block<3, 1>(3, c) == w)) << c;
  }
}

TEST(JacCommand, LinearRowsMatchFiniteDifferencesOfFkPositions) {
  const Outcome r = jac({"--q", join17(kQ), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Matrix6 J = matrix6(r.json()["J"]);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    std::vector<double> qp = kQ, qm = kQ;
    qp[i] += h;
    qm[i] -= h;
    const std::vector<double> pp =
        numbers(run_puma({"fk", "--q", join17(qp), "--json"}).json()["position"]);
    const std::vector<double> pm =
        numbers(run_puma({"fk", "--q", join17(qm), "--json"}).json()["position"]);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(J(k, i), (pp[k] - pm[k]) / (2 * h), 1e-7) << k << i;
  }
}

TEST(JacCommand, DegreesGiveTheSameJacobian) {
  std::vector<double> deg;
  deg.reserve(kQ.size());
  for (double x : kQ) deg.push_back(x * 180 / 3.141592653589793);
  const Matrix6 a = matrix6(jac({"--q", join17(kQ), "--json"}).json()["J"]);
  const Matrix6 b = matrix6(jac({"--q", join17(deg), "--deg", "--json"}).json()["J"]);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(JacCommand, UnknownFrameOrPointIsBadUsage) {
  const Outcome f = jac({"--q", join17(kQ), "--frame", "world"});
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_TRUE(contains(f.err, "--frame"));
  EXPECT_TRUE(contains(f.err, "base, tool"));
  const Outcome p = jac({"--q", join17(kQ), "--point", "elbow"});
  EXPECT_EQ(p.exit_code, 2);
  EXPECT_TRUE(contains(p.err, "--point"));
}

// A tool of 1e308 m printed det J = -inf with exit 0: --tool takes the model file's range.
TEST(JacCommand, AToolLengthBeyondTheModelRangeIsBadUsage) {
  for (const char* l6 : {"1e308", "-5.000001", "6"}) {
    const Outcome r = jac({"--q", join17(kQ), "--tool", l6});
    EXPECT_EQ(r.exit_code, 2) << l6 << "\n" << r.out;
    EXPECT_TRUE(r.out.empty()) << l6;
    EXPECT_TRUE(contains(r.err, "--tool: expected a length in [-5, 5] m"));
  }
  const Outcome ok = jac({"--q", join17(kQ), "--tool", "-5", "--json"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(JacCommand, WithoutJsonPrintsAReadableTable) {
  const Outcome r = jac({"--q", join17(kQ)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "det J"));
  EXPECT_TRUE(contains(r.out, "sigma_min"));
}

}  // namespace
}  // namespace puma_cli_test
