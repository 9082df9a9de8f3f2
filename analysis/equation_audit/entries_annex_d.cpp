// Audit entries of thesis Annex D (D.1)-(D.19): the PUMA 560 reduced to joints 2, 3, 5
// (θ1 = θ4 = θ6 = 0), printed for the wrist centre. Each printed formula is compared with the
// 6-DOF library at θ1 = θ4 = θ6 = 0, with lib/puma560/planar (checked against it) or with finite
// differences of the planar forward kinematics.
#include <cmath>

#include <Eigen/Dense>

#include "audit_entry.hpp"
#include "audit_math.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/planar/planar_forward_kinematics.hpp"
#include "puma560/planar/planar_jacobian.hpp"
#include "puma560/planar/planar_parameters.hpp"

namespace puma::equation_audit {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;

AuditEntry entry(std::string id, std::vector<std::string> numbers, std::string computes) {
  AuditEntry e = make_entry("D", std::move(id), std::move(numbers), std::move(computes));
  // Annex D is written for the wrist centre: no tool.
  e.adjust = [](AuditState& s) { s.l6 = 0; };
  return e;
}

PlanarJoints planar_q(const AuditState& s) { return planar_joints_of(s.q); }
PlanarJoints planar_qd(const AuditState& s) { return planar_joints_of(s.qd); }
PlanarJoints planar_qdd(const AuditState& s) { return planar_joints_of(s.qdd); }
PlanarParameters wrist_parameters(const AuditContext& c) {
  return planar_parameters(c.kinematics(0));
}

bool elbow_regular(const AuditContext& c, const AuditState& s) {
  const KinematicParameters k = c.kinematics(0);
  return std::abs(k.d4_m * std::cos(s.q(2)) - k.a3_m * std::sin(s.q(2))) > 0.02;
}

// (D.12) as printed: the wrist Jacobian J_w.
Matrix3d printed_Jw(const PlanarParameters& p, const PlanarJoints& q) {
  const double s2 = std::sin(q(0)), c2 = std::cos(q(0)), s23 = std::sin(q(0) + q(1)),
               c23 = std::cos(q(0) + q(1));
  Matrix3d J;
  J << -p.a2_m * s2 - p.a3_m * s23 + p.d4_m * c23, -p.a3_m * s23 + p.d4_m * c23, 0,     //
      -(p.a2_m * c2 + p.a3_m * c23 + p.d4_m * s23), -(p.a3_m * c23 + p.d4_m * s23), 0,  //
      1, 1, 1;
  return J;
}
// (D.16) as printed (labelled J_w: the derivative of J_w).
Matrix3d printed_Jw_dot(const PlanarParameters& p, const PlanarJoints& q, const PlanarJoints& qd) {
  const double s2 = std::sin(q(0)), c2 = std::cos(q(0)), s23 = std::sin(q(0) + q(1)),
               c23 = std::cos(q(0) + q(1));
  const double t2 = qd(0), t23 = qd(0) + qd(1);
  Matrix3d J;
  J << -(p.a2_m * c2 * t2 + p.a3_m * c23 * t23 + p.d4_m * s23 * t23),
      -(p.a3_m * c23 * t23 + p.d4_m * s23 * t23), 0,
      p.a2_m * s2 * t2 + p.a3_m * s23 * t23 - p.d4_m * c23 * t23,
      p.a3_m * s23 * t23 - p.d4_m * c23 * t23, 0,  //
      0, 0, 0;
  return J;
}
// (D.17) as printed, or with entry (3,2) corrected.
Matrix3d printed_Jw_inverse(const PlanarParameters& p, const PlanarJoints& q, bool fixed) {
  const double s2 = std::sin(q(0)), c2 = std::cos(q(0)), s3 = std::sin(q(1)), c3 = std::cos(q(1));
  const double s23 = std::sin(q(0) + q(1)), c23 = std::cos(q(0) + q(1));
  const double det = p.a2_m * p.d4_m * c3 - p.a2_m * p.a3_m * s3;
  Matrix3d M;
  M << -(p.a3_m * c23 + p.d4_m * s23), p.a3_m * s23 - p.d4_m * c23, 0,  //
      p.a2_m * c2 + p.a3_m * c23 + p.d4_m * s23, -(p.a2_m * s2 + p.a3_m * s23) + p.d4_m * c23,
      0,  //
      -p.a2_m * c2, (fixed ? 1 : -1) * p.a2_m * s2, det;
  return M / det;
}
VectorXd wrist_task(const PlanarParameters& p, const PlanarJoints& q) {
  return VectorXd(planar_forward_kinematics(p, q));
}

// The tests of the planar forward kinematics against the 6-DOF model.
std::vector<std::string> fk_tests() {
  return {"PlanarForwardKinematics.PoseEqualsSixDofDhProductWithLockedJoints",
          "PlanarForwardKinematics.WristCentreIsEqD2OfTheSixDofWristCentre"};
}

// The test of the planar inverse kinematics' two elbow solutions, (D.4)-(D.8).
std::vector<std::string> elbow_tests() {
  return {
      "PlanarInverseKinematics."
      "BothElbowSolutionsReproduceThePoseAndOneIsTheGeneratingConfiguration"};
}

// Thesis Annex D.1, the forward geometric model of the planar arm, (D.1)-(D.3).
void add_section_d_1_forward_geometric_model(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(D.1)", {"D.1"}, "0T6 at θ1 = θ4 = θ6 = 0");
    e.printed_text =
        "0T6 = [[c235, 0, s235, a2c2 + a3c23 + d4s23], [0, 1, 0, d2 + d3], [-s235, 0, c235, -a2s2 "
        "- a3s23 + d4c23]]";
    e.notation_note =
        "printed for the wrist centre (frame 6); the tool point adds l6 (s235, 0, c235), the third "
        "column";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(0);
      const double t2 = s.q(1), t3 = s.q(2), t5 = s.q(4), c235 = std::cos(t2 + t3 + t5),
                   s235 = std::sin(t2 + t3 + t5);
      const double c2 = std::cos(t2), s2 = std::sin(t2), c23 = std::cos(t2 + t3),
                   s23 = std::sin(t2 + t3);
      Eigen::Matrix<double, 3, 4> T;
      T << c235, 0, s235, k.a2_m * c2 + k.a3_m * c23 + k.d4_m * s23, 0, 1, 0, k.d2_m + k.d3_m,
          -s235, 0, c235, -k.a2_m * s2 - k.a3_m * s23 + k.d4_m * c23;
      return flat(T);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Pose X = link_frames(c.kinematics(0), embed_planar_joints(planar_q(s))).X_06();
      return flat(Eigen::Matrix<double, 3, 4>(X.matrix().topRows<3>()));
    };
    e.tests = fk_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.2)", {"D.2"}, "wrist centre in the arm plane y0 = d2 + d3");
    e.printed_text = "xw = a2c2 + a3c23 + d4s23, yw = d2 + d3, zw = -a2s2 - a3s23 + d4c23";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(0);
      const double t2 = s.q(1), t3 = s.q(2);
      return VectorXd(Vector3d(
          k.a2_m * std::cos(t2) + k.a3_m * std::cos(t2 + t3) + k.d4_m * std::sin(t2 + t3),
          k.d2_m + k.d3_m,
          -k.a2_m * std::sin(t2) - k.a3_m * std::sin(t2 + t3) + k.d4_m * std::cos(t2 + t3)));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(wrist_centre(c.kinematics(0), embed_planar_joints(planar_q(s))));
    };
    e.tests = fk_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.3)", {"D.3"}, "planar task coordinates (xw, zw, β) of the wrist");
    e.printed_text = "xw, zw as (D.2), β = θ2 + θ3 + θ5";
    e.notation_note =
        "β is the angle of R_06 = RotY(β) about +y0 (the text calls it a polar coordinate; the "
        "polar angle of the "
        "tool axis in (x0, z0) is π/2 - β); wrist centre only";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(0);
      const double t2 = s.q(1), t3 = s.q(2), t5 = s.q(4);
      return VectorXd(
          Vector3d(k.a2_m * std::cos(t2) + k.a3_m * std::cos(t2 + t3) + k.d4_m * std::sin(t2 + t3),
                   -k.a2_m * std::sin(t2) - k.a3_m * std::sin(t2 + t3) + k.d4_m * std::cos(t2 + t3),
                   t2 + t3 + t5));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Pose X = link_frames(c.kinematics(0), embed_planar_joints(planar_q(s))).X_06();
      const Matrix3d R = X.rotation();
      const double phi = std::atan2(R(0, 2), R(0, 0)), beta = s.q(1) + s.q(2) + s.q(4);
      return VectorXd(Vector3d(X.translation().x(), X.translation().z(), beta + wrap(phi - beta)));
    };
    e.tests = {"PlanarForwardKinematics.TaskCoordinatesAreTheSixDofPoseProjectedOnTheArmPlane"};
    out.push_back(e);
  }
}

// Thesis Annex D.2, the inverse geometric model of the planar arm, (D.4)-(D.12).
void add_section_d_2_inverse_geometric_model(std::vector<AuditEntry>& out) {
  {
    AuditEntry e =
        entry("(D.4)-(D.6)", {"D.4", "D.5", "D.6"}, "elbow equation of the planar model");
    e.printed_text =
        "xw² + zw² = a2² + a3² + d4² + 2a2a3c3 + 2a2d4s3;  a3c3 + d4s3 = ((xw² + zw²) - (a2² + a3² "
        "+ d4²)) / 2a2 = A;  "
        "d4 = ρ cos ψ, a3 = ρ sin ψ, ψ = atan2(a3, d4)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const double c3 = std::cos(s.q(2)), s3 = std::sin(s.q(2)), rho = std::hypot(p.a3_m, p.d4_m),
                   psi = std::atan2(p.a3_m, p.d4_m);
      return VectorXd(Eigen::Vector4d(p.a2_m * p.a2_m + p.a3_m * p.a3_m + p.d4_m * p.d4_m +
                                          2 * p.a2_m * p.a3_m * c3 + 2 * p.a2_m * p.d4_m * s3,
                                      p.a3_m * c3 + p.d4_m * s3, rho * std::cos(psi),
                                      rho * std::sin(psi)));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const double r2 = planar_wrist_centre(p, planar_q(s)).squaredNorm();
      return VectorXd(Eigen::Vector4d(
          r2, (r2 - (p.a2_m * p.a2_m + p.a3_m * p.a3_m + p.d4_m * p.d4_m)) / (2 * p.a2_m), p.d4_m,
          p.a3_m));
    };
    e.tests = elbow_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.7)", {"D.7"}, "θ3: the two elbow solutions of the planar model");
    e.printed_text = "θ3 = atan2(A, ±√(ρ² - A²)) - atan2(a3, d4)";
    e.accept = elbow_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const double r2 = planar_wrist_centre(p, planar_q(s)).squaredNorm();
      const double A = (r2 - (p.a2_m * p.a2_m + p.a3_m * p.a3_m + p.d4_m * p.d4_m)) / (2 * p.a2_m);
      const double root = std::sqrt(p.a3_m * p.a3_m + p.d4_m * p.d4_m - A * A),
                   psi = std::atan2(p.a3_m, p.d4_m);
      return scalar(std::min(std::abs(wrap(std::atan2(A, root) - psi - s.q(2))),
                             std::abs(wrap(std::atan2(A, -root) - psi - s.q(2)))));
    };
    e.reference = [](const AuditContext&, const AuditState&) { return scalar(0); };
    e.tests = elbow_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.8)", {"D.8"}, "θ2 from k1, k2 (and the k1/k2 form of (D.3), c2, s2)");
    e.printed_text =
        "xw = k1c2 + k2s2, zw = k2c2 - k1s2, k1 = a2 + a3c3 + d4s3, k2 = d4c3 - a3s3;  c2 = (k1xw "
        "+ k2zw)/(k1² + k2²), "
        "s2 = (k2xw - k1zw)/(k1² + k2²);  θ2 = atan2(k2xw - k1zw, k1xw + k2zw)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const Eigen::Vector2d w = planar_wrist_centre(p, planar_q(s));
      const double c2 = std::cos(s.q(1)), s2 = std::sin(s.q(1)), c3 = std::cos(s.q(2)),
                   s3 = std::sin(s.q(2));
      const double k1 = p.a2_m + p.a3_m * c3 + p.d4_m * s3, k2 = p.d4_m * c3 - p.a3_m * s3,
                   n = k1 * k1 + k2 * k2;
      Eigen::Matrix<double, 5, 1> v;
      v << k1 * c2 + k2 * s2, k2 * c2 - k1 * s2, (k1 * w.x() + k2 * w.y()) / n,
          (k2 * w.x() - k1 * w.y()) / n,
          wrap(std::atan2(k2 * w.x() - k1 * w.y(), k1 * w.x() + k2 * w.y()) - s.q(1));
      return VectorXd(v);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Eigen::Vector2d w = planar_wrist_centre(wrist_parameters(c), planar_q(s));
      Eigen::Matrix<double, 5, 1> v;
      v << w.x(), w.y(), std::cos(s.q(1)), std::sin(s.q(1)), 0;
      return VectorXd(v);
    };
    e.tests = elbow_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.9)", {"D.9"}, "θ5 from the orientation");
    e.printed_text = "θ5 = β - (θ2 + θ3)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Matrix3d R =
          link_frames(c.kinematics(0), embed_planar_joints(planar_q(s))).X_06().rotation();
      return scalar(wrap(std::atan2(R(0, 2), R(0, 0)) - (s.q(1) + s.q(2)) - s.q(4)));
    };
    e.reference = [](const AuditContext&, const AuditState&) { return scalar(0); };
    e.tests = {"PlanarInverseKinematics.EverySolutionIsASixDofSolutionWithJoints146AtZero"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.10)-(D.12)", {"D.10", "D.11", "D.12"},
                         "first-order kinematics of the wrist, J_w");
    e.printed_text =
        "ẋw = -a2s2θ̇2 - a3s23θ̇23 + d4c23θ̇23, żw = -a2c2θ̇2 - a3c23θ̇23 - d4s23θ̇23, β̇ = θ̇2 + θ̇3 + θ̇5; "
        " "
        "J_w = [[-a2s2 - a3s23 + d4c23, -a3s23 + d4c23, 0], [-(a2c2 + a3c23 + d4s23), -(a3c23 + "
        "d4s23), 0], [1, 1, 1]]";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const PlanarJoints q = planar_q(s), qd = planar_qd(s);
      const double s2 = std::sin(q(0)), c2 = std::cos(q(0)), s23 = std::sin(q(0) + q(1)),
                   c23 = std::cos(q(0) + q(1)), t23 = qd(0) + qd(1);
      const Vector3d d10(-p.a2_m * s2 * qd(0) - p.a3_m * s23 * t23 + p.d4_m * c23 * t23,
                         -p.a2_m * c2 * qd(0) - p.a3_m * c23 * t23 - p.d4_m * s23 * t23, qd.sum());
      return join({VectorXd(d10), VectorXd(printed_Jw(p, q) * qd)});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const VectorXd v =
          fd1([&](double t) { return wrist_task(p, planar_q(s) + t * planar_qd(s)); });
      return join({v, v});
    };
    e.tolerance = 1e-8;
    e.tests = {"PlanarJacobian.EqualsFiniteDifferencesOfPlanarForwardKinematics",
               "PlanarJacobian.EqualsRowsVxVzWyOfTheSixDofToolJacobian"};
    out.push_back(e);
  }
}

// Thesis Annex D.3, the forward kinematic model of the planar arm (the wrist Jacobian and its
// derivative), (D.13)-(D.16).
void add_section_d_3_forward_kinematic_model(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(D.13)-(D.15)", {"D.13", "D.14", "D.15"},
                         "second-order kinematics Ẍ = J_w θ̈ + J̇_w θ̇ (J̇_w = dJ_w/dt)");
    e.printed_text = "Ẍ = J_w θ̈ + J̇_w θ̇, J̇_w = d/dt J_w";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      const PlanarJoints q = planar_q(s), qd = planar_qd(s);
      const VectorXd Jdot_qd =
          fd1([&](double t) { return VectorXd(printed_Jw(p, q + t * qd) * qd); });
      return VectorXd(printed_Jw(p, q) * planar_qdd(s) + Jdot_qd);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      return fd2([&](double t) {
        return wrist_task(p, planar_q(s) + t * planar_qd(s) + 0.5 * t * t * planar_qdd(s));
      });
    };
    e.tolerance = 1e-5;
    e.tests = {"PlanarJacobian.DerivativeEqualsFiniteDifferenceAlongThePathAndTheSixDofDerivative"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.16)", {"D.16"}, "derivative of the wrist Jacobian");
    e.printed_text =
        "J_w = [[-(a2c2θ̇2 + a3c23θ̇23 + d4s23θ̇23), -(a3c23θ̇23 + d4s23θ̇23), 0], [a2s2θ̇2 + a3s23θ̇23 - "
        "d4c23θ̇23, "
        "a3s23θ̇23 - d4c23θ̇23, 0], [0, 0, 0]]";
    e.notation_note = "labelled J_w; it is J̇_w of (D.14), whose entries are right";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      return flat(printed_Jw_dot(wrist_parameters(c), planar_q(s), planar_qd(s)));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      return fd1(
          [&](double t) { return flat(planar_jacobian(p, planar_q(s) + t * planar_qd(s))); });
    };
    e.tolerance = 1e-8;
    e.tests = {"PlanarJacobian.DerivativeEqualsFiniteDifferenceAlongThePathAndTheSixDofDerivative"};
    out.push_back(e);
  }
}

// Thesis Annex D.4, the inverse kinematic model of the planar arm (J_w^-1 and its singularity),
// (D.17)-(D.19).
void add_section_d_4_inverse_kinematic_model(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(D.17)", {"D.17"}, "closed-form inverse of J_w and det J_w");
    e.printed_text =
        "J_w^-1 = (1/det) [[-(a3c23 + d4s23), a3s23 - d4c23, 0], [a2c2 + a3c23 + d4s23, -(a2s2 + "
        "a3s23) + d4c23, 0], "
        "[-a2c2, -a2s2, a2d4c3 - a2a3s3]], det J_w = a2d4c3 - a2a3s3";
    e.corrected_text =
        "entry (3,2) = +a2 s2 (the third row of the inverse of [[a, b, 0], [c, d, 0], [1, 1, 1]] "
        "is (c - d, b - a, Δ)/Δ, "
        "and b - a = a2 s2); with the tool, J_E^-1 = J_w^-1 (I - u e3ᵀ), u = l6 (cos φ, -sin φ, 0)";
    e.consequence =
        "as printed θ̇5 = (J_w^-1 Ẋ)_3 is wrong whenever ż ≠ 0; the library's "
        "planar_jacobian_inverse uses the corrected entry";
    e.failure_class = FailureClass::typo;
    e.accept = elbow_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      return join(
          {flat(printed_Jw_inverse(p, planar_q(s), false)),
           scalar(p.a2_m * p.d4_m * std::cos(s.q(2)) - p.a2_m * p.a3_m * std::sin(s.q(2)))});
    };
    e.corrected = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      return join(
          {flat(printed_Jw_inverse(p, planar_q(s), true)),
           scalar(p.a2_m * p.d4_m * std::cos(s.q(2)) - p.a2_m * p.a3_m * std::sin(s.q(2)))});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Matrix3d J = planar_jacobian(wrist_parameters(c), planar_q(s));
      return join({flat(Matrix3d(J.inverse())), scalar(J.determinant())});
    };
    e.tolerance = 1e-9;
    e.tests = {"PlanarDifferentialInverse.ClosedFormInverseIsTheInverseOfTheJacobian",
               "PlanarDifferentialInverse.PrintedEqD17Entry32SignIsWrong"};
    out.push_back(e);
  }
  for (int which = 0; which < 2; ++which) {
    const bool d19 = which == 1;
    AuditEntry e = entry(d19 ? "(D.19)" : "(D.18)", {d19 ? "D.19" : "D.18"},
                         d19 ? "joint accelerations from task motion only"
                             : "joint accelerations from the task acceleration and θ̇");
    e.printed_text = d19 ? "θ̈ = J_w^-1 Ẍ - J̇_w J_w^-1 Ẋ" : "θ̈ = J_w^-1 Ẍ - J̇_w θ̇";
    e.corrected_text =
        d19 ? "θ̈ = J_w^-1 (Ẍ - J̇_w(θ, J_w^-1 Ẋ) J_w^-1 Ẋ)" : "θ̈ = J_w^-1 (Ẍ - J̇_w θ̇) (from (D.13))";
    e.consequence =
        "as printed a task acceleration is subtracted from a joint acceleration (missing "
        "parentheses); the joint "
        "accelerations are wrong wherever J̇_w θ̇ ≠ 0. The library's planar_joint_acceleration / "
        "planar_joint_motion use the corrected form";
    e.failure_class = FailureClass::typo;
    e.accept = elbow_regular;
    auto evaluate = [d19](const AuditContext& c, const AuditState& s, bool fixed) {
      const PlanarParameters p = wrist_parameters(c);
      const PlanarJoints q = planar_q(s), qd = planar_qd(s);
      const Matrix3d J = planar_jacobian(p, q), Jinv = printed_Jw_inverse(p, q, true),
                     Jdot = printed_Jw_dot(p, q, qd);
      const Vector3d Xd = J * qd,
                     Xdd = J * planar_qdd(s) + planar_jacobian_derivative(p, q, qd) * qd;
      // d19: θ̇ is not given, it is J^-1 Ẋ (the same θ̇ here).
      const Vector3d qd_used = d19 ? Vector3d(Jinv * Xd) : Vector3d(qd);
      const Matrix3d Jdot_used = d19 ? printed_Jw_dot(p, q, qd_used) : Jdot;
      if (fixed) return VectorXd(Jinv * (Xdd - Jdot_used * qd_used));
      return VectorXd(Jinv * Xdd - Jdot_used * qd_used);
    };
    e.printed = [evaluate](const AuditContext& c, const AuditState& s) {
      return evaluate(c, s, false);
    };
    e.corrected = [evaluate](const AuditContext& c, const AuditState& s) {
      return evaluate(c, s, true);
    };
    e.reference = [](const AuditContext&, const AuditState& s) { return VectorXd(planar_qdd(s)); };
    e.tolerance = 1e-8;
    e.tests = {"PlanarDifferentialInverse.JointMotionFromTaskMotionReproducesTheJointMotion",
               "PlanarDifferentialInverse.PrintedEqD18And19MissTheInverseOnTheVelocityTerm"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(D.19) singularity", {"D.19"}, "the elbow singularity of J_w");
    e.printed_text = "Δ = a2d4c3 - a2a3s3 = 0 ⇒ tg θ3 = d4/a3, θ3 = arctan(d4/a3)";
    e.notation_note =
        "arctan(d4/a3) (≈ -87.3°, the folded arm) is one of the two singular values; the other is "
        "θ3 + π = "
        "atan2(d4, a3) ≈ 92.7° (the stretched arm)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const PlanarParameters p = wrist_parameters(c);
      PlanarJoints q = planar_q(s);
      const double det_here = p.a2_m * p.d4_m * std::cos(q(1)) - p.a2_m * p.a3_m * std::sin(q(1));
      q(1) = std::atan(p.d4_m / p.a3_m);
      const double det_singular = planar_jacobian(p, q).determinant();
      q(1) += kPi;
      return VectorXd(Vector3d(det_here, det_singular, planar_jacobian(p, q).determinant()));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(
          Vector3d(planar_jacobian(wrist_parameters(c), planar_q(s)).determinant(), 0, 0));
    };
    e.tolerance = 1e-12;
    e.tests = {
        "PlanarJacobian.BothSingularTheta3ValuesZeroTheDeterminant",
        "PlanarJacobian.DeterminantIsEqD19IndependentOfToolLengthAndEqualsTheSixDofElbowFactor"};
    out.push_back(e);
  }
}

}  // namespace

std::vector<AuditEntry> annex_d_entries() {
  std::vector<AuditEntry> out;
  add_section_d_1_forward_geometric_model(out);
  add_section_d_2_inverse_geometric_model(out);
  add_section_d_3_forward_kinematic_model(out);
  add_section_d_4_inverse_kinematic_model(out);
  return out;
}

}  // namespace puma::equation_audit
