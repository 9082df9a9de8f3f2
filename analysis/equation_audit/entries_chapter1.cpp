// Audit entries of thesis chapter 1, kinematics (1.2)-(1.76): forward kinematics, Euler
// angles, the analytic inverse kinematics, the Jacobians and the inverse kinematic model.
// Each printed formula is typed in as printed (r_ij, c_i, s_i as in the thesis) and compared
// with the verified library (lib/puma560/kinematics, itself checked against KDL and finite
// differences) or with finite differences of the forward kinematics.
#include <cmath>

#include <Eigen/Dense>

#include "audit_entry.hpp"
#include "audit_math.hpp"
#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"

namespace puma::equation_audit {
namespace {

using Eigen::Matrix3d;
using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::VectorXd;

AuditEntry entry(std::string id, std::vector<std::string> numbers, std::string computes) {
  return make_entry("1", std::move(id), std::move(numbers), std::move(computes));
}

AuditEntry definition(std::string id, std::vector<std::string> numbers, std::string computes,
                      std::string reason) {
  return make_definition(entry(std::move(id), std::move(numbers), std::move(computes)),
                         std::move(reason));
}

Matrix4d homogeneous(const Matrix3d& R, const Vector3d& p) {
  Matrix4d T = Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R;
  T.topRightCorner<3, 1>() = p;
  return T;
}
VectorXd top3x4(const Matrix4d& T) { return flat(T.topRows<3>().eval()); }
Matrix4d rows3x4(std::initializer_list<double> v) {
  Matrix4d T = Matrix4d::Identity();
  auto it = v.begin();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) T(i, j) = *it++;
  return T;
}

LinkFrames frames(const AuditContext& c, const AuditState& s) {
  return link_frames(c.kinematics(s.l6), s.q);
}
// X_0i as a 4x4 matrix, i = 0 (base) .. 6, and E (i = 7).
Matrix4d X0(const LinkFrames& f, int i) {
  return i == 0 ? Matrix4d::Identity() : f.X_0i[i - 1].matrix();
}

// Printed link transforms (1.3)-(1.8).
Matrix4d printed_link(const KinematicParameters& k, int i, const Trig& t) {
  const double c = t.c[i], s = t.s[i];
  switch (i) {
    case 1: return rows3x4({c, -s, 0, 0, s, c, 0, 0, 0, 0, 1, 0});
    case 2: return rows3x4({c, -s, 0, 0, 0, 0, 1, k.d2_m, -s, -c, 0, 0});
    case 3: return rows3x4({c, -s, 0, k.a2_m, s, c, 0, 0, 0, 0, 1, k.d3_m});
    case 4: return rows3x4({c, -s, 0, k.a3_m, 0, 0, -1, -k.d4_m, s, c, 0, 0});
    case 5: return rows3x4({c, -s, 0, 0, 0, 0, 1, 0, -s, -c, 0, 0});
    default: return rows3x4({c, -s, 0, 0, 0, 0, -1, 0, s, c, 0, 0});
  }
}
Matrix4d printed_tool(double l6) {
  return rows3x4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, l6});
}  // (1.9)

// (1.11) as printed.
Matrix4d printed_0T3(const KinematicParameters& k, const Trig& t) {
  const double d = k.d2_m + k.d3_m, a2 = k.a2_m;
  // clang-format off
  return rows3x4({t.c[1] * t.c23, -t.c[1] * t.s23, -t.s[1], -t.s[1] * d + t.c[1] * t.c[2] * a2,
                  t.s[1] * t.c23, -t.s[1] * t.s23, t.c[1], t.c[1] * d + t.s[1] * t.c[2] * a2,
                  -t.s23, -t.c23, 0, -a2 * t.s[2]});
  // clang-format on
}
// (1.12) as printed.
Matrix4d printed_3T6(const KinematicParameters& k, const Trig& t) {
  const double c4 = t.c[4], s4 = t.s[4], c5 = t.c[5], s5 = t.s[5], c6 = t.c[6], s6 = t.s[6];
  // clang-format off
  return rows3x4({c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5, k.a3_m,
                  s5 * c6, -s5 * s6, -c5, -k.d4_m,
                  s4 * c5 * c6 + c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * s5, 0});
  // clang-format on
}

// The wrist centre w and the rotation r of 0T6 from the verified forward kinematics.
struct WristPose {
  Vector3d w;
  Matrix3d r;
};
WristPose wrist_pose(const AuditContext& c, const AuditState& s) {
  const LinkFrames f = frames(c, s);
  return {f.X_06().translation(), f.X_06().rotation()};
}

// Rejects states near a singularity of the inverse kinematics' formulas (s5, the shoulder
// radius and the elbow discriminant).
bool ik_regular(const AuditContext& c, const AuditState& s) {
  const KinematicParameters k = c.kinematics(s.l6);
  const Trig t = trig(s.q);
  const double px1 = k.d4_m * t.s23 + k.a2_m * t.c[2] + k.a3_m * t.c23;
  const double elbow = k.d4_m * t.c[3] - k.a3_m * t.s[3];
  return std::abs(t.s[5]) > 0.05 && std::abs(px1) > 0.02 && std::abs(elbow) > 0.02;
}

// Smallest wrapped distance from `truth` to any of the candidate angles.
double nearest(double truth, std::initializer_list<double> candidates) {
  double best = 1e300;
  for (double v : candidates) best = std::min(best, std::abs(wrap(v - truth)));
  return best;
}

// X = (P, alpha, beta, gamma) of the tool at q (1.18), Euler angles by (1.15).
VectorXd task_pose(const KinematicParameters& k, const JointVector& q) {
  const Pose X = forward_kinematics_dh(k, q);
  return join({VectorXd(X.translation()), VectorXd(euler_zyz_printed(X.rotation()))});
}
bool euler_regular(const AuditContext& c, const AuditState& s) {
  const Matrix3d R = forward_kinematics_dh(c.kinematics(s.l6), s.q).rotation();
  return std::abs(R(2, 2)) < 0.99;
}
// The analytic Jacobian (1.67) with the printed E_zyz (1.63).
Eigen::Matrix<double, 6, 6> analytic_jacobian_printed(const KinematicParameters& k,
                                                      const JointVector& q) {
  const Pose X = forward_kinematics_dh(k, q);
  const Vector3d e = euler_zyz_printed(X.rotation());
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Identity();
  D.bottomRightCorner<3, 3>() = euler_rate_matrix_printed(e(0), e(1)).inverse();
  return D * geometric_jacobian(k, q, JacobianPoint::tool, JacobianFrame::base);
}

// Twist (v_P, omega) of the point P(q) along q_dot by finite differences, frame 0.
Eigen::Matrix<double, 6, 1> twist_fd(const KinematicParameters& k, const JointVector& q,
                                     const JointVector& qd,
                                     int frame_index /* 6: frame 6, 7: E */) {
  auto pose = [&](double t) {
    const LinkFrames f = link_frames(k, q + t * qd);
    return frame_index == 7 ? f.X_0E() : f.X_06();
  };
  const VectorXd v = fd1([&](double t) { return VectorXd(pose(t).translation()); });
  const Vector3d w = angular_velocity_fd([&](double t) { return Matrix3d(pose(t).rotation()); });
  Eigen::Matrix<double, 6, 1> V;
  V << v, w;
  return V;
}

// The test of the library's closed form against the DH product.
std::vector<std::string> dh_tests() {
  return {"ForwardKinematics.ClosedFormEqualsDhProductAtRandomStates"};
}

// Thesis §1.3.1, the forward geometric model: the modified-DH link transforms, the tool
// transform and the closed forms of 0T3, 3T6 and 0TE, (1.1)-(1.13).
void add_section_1_3_1_forward_kinematics(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(1.2)", {"1.2"}, "modified-DH link transform T(i-1,i)");
    e.printed_text = "[[cθ, -sθ, 0, a], [sθ cα, cθ cα, -sα, -sα d], [sθ sα, cθ sα, cα, cα d]]";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      VectorXd all(0);
      for (int i = 0; i < 6; ++i) {
        const double ct = std::cos(s.q(i)), st = std::sin(s.q(i)), ca = k.cos_alpha_prev[i],
                     sa = k.sin_alpha_prev[i];
        const double a = k.a_prev_m[i], d = k.d_m[i];
        all = join({all, top3x4(rows3x4({ct, -st, 0, a, st * ca, ct * ca, -sa, -sa * d, st * sa,
                                         ct * sa, ca, ca * d}))});
      }
      return all;
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      VectorXd all(0);
      for (int i = 0; i < 6; ++i) {
        // RotX(alpha) TransX(a) RotZ(theta) TransZ(d), from independent axis rotations.
        const double alpha = std::atan2(k.sin_alpha_prev[i], k.cos_alpha_prev[i]);
        const Matrix4d T = homogeneous(rot_x(alpha), Vector3d::Zero()) *
                           homogeneous(Matrix3d::Identity(), Vector3d(k.a_prev_m[i], 0, 0)) *
                           homogeneous(rot_z(s.q(i)), Vector3d::Zero()) *
                           homogeneous(Matrix3d::Identity(), Vector3d(0, 0, k.d_m[i]));
        all = join({all, top3x4(T)});
      }
      return all;
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  for (int i = 1; i <= 6; ++i) {
    const std::string n = "1." + std::to_string(i + 2);
    AuditEntry e = entry(
        "(" + n + ")", {n},
        "link transform " + std::to_string(i - 1) + "T" + std::to_string(i) + " of the PUMA 560");
    e.printed_text = "the printed 4x4 matrix of " + std::to_string(i - 1) + "T" + std::to_string(i);
    e.printed = [i](const AuditContext& c, const AuditState& s) {
      return top3x4(printed_link(c.kinematics(s.l6), i, trig(s.q)));
    };
    e.reference = [i](const AuditContext& c, const AuditState& s) {
      return top3x4(dh_link_transform(c.kinematics(s.l6), i - 1, s.q(i - 1)).matrix());
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.9)", {"1.9"}, "tool transform 6TE");
    e.printed_text = "6TE = [I, (0, 0, l6)]";
    e.printed = [](const AuditContext&, const AuditState& s) { return top3x4(printed_tool(s.l6)); };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      return top3x4((f.X_06().inverse() * f.X_0E()).matrix());
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.10)", {"1.10"}, "tool pose 0TE as the product 0T3 3T6 6TE");
    e.printed_text = "0TE = 0T3 · 3T6 · 6TE (with the printed (1.11), (1.12), (1.9))";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      return top3x4(printed_0T3(k, t) * printed_3T6(k, t) * printed_tool(s.l6));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return top3x4(forward_kinematics_dh(c.kinematics(s.l6), s.q).matrix());
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.11)", {"1.11"}, "closed form of 0T3");
    e.printed_text =
        "0T3 = [[c1c23, -c1s23, -s1, -s1(d2+d3)+c1c2a2], [s1c23, -s1s23, c1, c1(d2+d3)+s1c2a2], "
        "[-s23, -c23, 0, -a2s2]]";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      return top3x4(printed_0T3(c.kinematics(s.l6), trig(s.q)));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return top3x4(X0(frames(c, s), 3));
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.12)", {"1.12"}, "closed form of 3T6");
    e.printed_text =
        "3T6 = [[c4c5c6-s4s6, -c4c5s6-s4c6, c4s5, a3], [s5c6, -s5s6, -c5, -d4], [s4c5c6+c4s6, "
        "-s4c5s6+c4c6, s4s5, 0]]";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      return top3x4(printed_3T6(c.kinematics(s.l6), trig(s.q)));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      return top3x4(X0(f, 3).inverse() * X0(f, 6));
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  {
    AuditEntry e =
        entry("(1.13)", {"1.13"}, "closed form of the tool pose 0TE: r_ij and P with the tool l6");
    e.printed_text = "r11 ... r33, Px, Py, Pz as printed below (1.13)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      const double c1 = t.c[1], s1 = t.s[1], c2 = t.c[2], s2 = t.s[2], c4 = t.c[4], s4 = t.s[4],
                   c5 = t.c[5], s5 = t.s[5], c6 = t.c[6], s6 = t.s[6], c23 = t.c23, s23 = t.s23;
      const double d = k.d2_m + k.d3_m, a2 = k.a2_m, a3 = k.a3_m, d4 = k.d4_m, l6 = s.l6;
      const double r11 =
          c1 * c23 * (c4 * c5 * c6 - s4 * s6) - c1 * s23 * s5 * c6 - s1 * (s4 * c5 * c6 + c4 * s6);
      const double r12 = -c1 * c23 * (c4 * c5 * s6 + s4 * c6) + c1 * s23 * s5 * s6 -
                         s1 * (-s4 * c5 * s6 + c4 * c6);
      const double r13 = c1 * c23 * c4 * s5 + c1 * s23 * c5 - s1 * s4 * s5;
      const double r21 =
          s1 * c23 * (c4 * c5 * c6 - s4 * s6) - s1 * s23 * s5 * c6 + c1 * (s4 * c5 * c6 + c4 * s6);
      const double r22 = -s1 * c23 * (c4 * c5 * s6 + s4 * c6) + s1 * s23 * s5 * s6 +
                         c1 * (-s4 * c5 * s6 + c4 * c6);
      const double r23 = s1 * c23 * c4 * s5 + s1 * s23 * c5 + c1 * s4 * s5;
      const double r31 = -s23 * (c4 * c5 * c6 - s4 * s6) - c23 * s5 * c6;
      const double r32 = s23 * (c4 * c5 * s6 + s4 * c6) + c23 * s5 * s6;
      const double r33 = -s23 * c4 * s5 + c23 * c5;
      const double Px = -s1 * d + c1 * c2 * a2 + c1 * c23 * (a3 + c4 * s5 * l6) +
                        c1 * s23 * (d4 + c5 * l6) - s1 * s4 * s5 * l6;
      const double Py = c1 * d + s1 * c2 * a2 + s1 * c23 * (a3 + c4 * s5 * l6) +
                        s1 * s23 * (d4 + c5 * l6) + c1 * s4 * s5 * l6;
      const double Pz = -s2 * a2 - s23 * (a3 + c4 * s5 * l6) + c23 * (d4 + c5 * l6);
      return top3x4(rows3x4({r11, r12, r13, Px, r21, r22, r23, Py, r31, r32, r33, Pz}));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return top3x4(forward_kinematics_dh(c.kinematics(s.l6), s.q).matrix());
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
}

// Thesis §1.3.1, the Z-Y-Z Euler angles and the operational coordinates, (1.14)-(1.18).
void add_section_1_3_1_euler_angles(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(1.14)", {"1.14"}, "rotation matrix of the Z-Y-Z Euler angles");
    e.printed_text =
        "R_xyz = [[cαcβcγ-sαsγ, -cαcβsγ-sαcγ, cαsβ], [sαcβcγ+cαsγ, -sαcβsγ+cαcγ, sαsβ], [-sβcγ, "
        "sβsγ, cβ]]";
    e.notation_note =
        "labelled R_xyz; the matrix is R_zyz = RotZ(α) RotY(β) RotZ(γ), as the text before it says";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const double a = kPi * s.x(0), b = kPi * s.x(1), g = kPi * s.x(2);
      const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b),
                   cg = std::cos(g), sg = std::sin(g);
      Matrix3d R;
      R << ca * cb * cg - sa * sg, -ca * cb * sg - sa * cg, ca * sb,  //
          sa * cb * cg + ca * sg, -sa * cb * sg + ca * cg, sa * sb,   //
          -sb * cg, sb * sg, cb;
      return flat(R);
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return flat(rotation_zyz(kPi * s.x(0), kPi * s.x(1), kPi * s.x(2)));
    };
    e.tests = {"EulerZyz.MatrixIsRotZRotYRotZ"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.15)", {"1.15"}, "Z-Y-Z Euler angles of a rotation, sin β ≠ 0");
    e.printed_text =
        "β = atan2(√(r31²+r32²), r33), α = atan2(r23/sβ, r13/sβ), γ = atan2(r32/sβ, -r31/sβ)";
    e.adjust = [](AuditState& s) { s.x(1) = 0.5 + 0.45 * s.x(1); };  // beta in (0.05 pi, 0.95 pi)
    e.printed = [](const AuditContext&, const AuditState& s) {
      return VectorXd(euler_zyz_printed(rotation_zyz(kPi * s.x(0), kPi * s.x(1), kPi * s.x(2))));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return VectorXd(Vector3d(kPi * s.x(0), kPi * s.x(1), kPi * s.x(2)));
    };
    e.tests = {"EulerZyz.RegularCaseRecoversAngles"};
    out.push_back(e);
  }
  for (int pi_case = 0; pi_case < 2; ++pi_case) {
    AuditEntry e = entry(
        pi_case ? "(1.17)" : "(1.16)", {pi_case ? "1.17" : "1.16"},
        pi_case ? "Euler angles at β = π (α set to 0)" : "Euler angles at β = 0 (α set to 0)");
    e.printed_text =
        pi_case ? "β = π, α = 0, γ = atan2(r12, -r11)" : "β = 0, α = 0, γ = atan2(-r12, r11)";
    e.printed = [pi_case](const AuditContext&, const AuditState& s) {
      const Matrix3d R = rotation_zyz(kPi * s.x(0), pi_case ? kPi : 0.0, kPi * s.x(2));
      const double gamma = pi_case ? std::atan2(R(0, 1), -R(0, 0)) : std::atan2(-R(0, 1), R(0, 0));
      return flat(rotation_zyz(0, pi_case ? kPi : 0.0, gamma));
    };
    e.reference = [pi_case](const AuditContext&, const AuditState& s) {
      return flat(rotation_zyz(kPi * s.x(0), pi_case ? kPi : 0.0, kPi * s.x(2)));
    };
    e.tests = {pi_case ? "EulerZyz.BetaPiCaseKeepsGammaMinusAlpha"
                       : "EulerZyz.BetaZeroCaseKeepsAlphaPlusGamma"};
    out.push_back(e);
  }
  out.push_back(definition("(1.18)", {"1.18"}, "operational coordinates X = (P, α, β, γ)",
                           "definition of X; used by (1.62)-(1.67)"));
}

// Thesis §1.3.2, the inverse geometric model: the wrist centre, 0T6 and 1T6, and the shoulder
// equation, (1.19)-(1.27).
void add_section_1_3_2_wrist_centre_and_shoulder_equation(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(1.19)-(1.21)", {"1.19", "1.20", "1.21"},
                         "tool point from the wrist centre and back");
    e.printed_text = "0TE = 0T6 · 6TE;  P = w + l6 (r13, r23, r33);  w = P - l6 (r13, r23, r33)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      const Matrix4d T = X0(f, 6) * printed_tool(s.l6);
      const Vector3d w = f.X_06().translation(), z = f.X_06().rotation().col(2),
                     P = f.X_0E().translation();
      return join({top3x4(T), VectorXd(w + s.l6 * z), VectorXd(P - s.l6 * z)});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      return join({top3x4(f.X_0E().matrix()), VectorXd(f.X_0E().translation()),
                   VectorXd(f.X_06().translation())});
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.22)", {"1.22"}, "0T6 as the product of the six link transforms");
    e.printed_text = "0T6 = 0T1(θ1) 1T2(θ2) 2T3(θ3) 3T4(θ4) 4T5(θ5) 5T6(θ6)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      Matrix4d T = Matrix4d::Identity();
      for (int i = 1; i <= 6; ++i) T = T * printed_link(k, i, t);
      return top3x4(T);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return top3x4(forward_kinematics(c.kinematics(0), s.q).matrix());
    };
    e.tests = dh_tests();
    out.push_back(e);
  }
  out.push_back(definition(
      "(1.23)", {"1.23"}, "[0T1]^-1 0T6 = 1T6",
      "identity: (1.22) premultiplied by [0T1]^-1; its content is checked in (1.24)-(1.26)"));
  {
    AuditEntry e = entry("(1.24)", {"1.24"}, "closed form of 1T6 (entries 1r_ij, 1P)");
    e.printed_text =
        "1r11 = c23c4c5c6 - c23s4s6 - s23s5c6, ..., 1Px = c23a3 + s23d4 + c2a2, 1Py = d2 + d3, 1Pz "
        "= -s23a3 + c23d4 - a2s2";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      const double c2 = t.c[2], s2 = t.s[2], c4 = t.c[4], s4 = t.s[4], c5 = t.c[5], s5 = t.s[5],
                   c6 = t.c[6], s6 = t.s[6], c23 = t.c23, s23 = t.s23;
      return top3x4(
          rows3x4({c23 * c4 * c5 * c6 - c23 * s4 * s6 - s23 * s5 * c6,
                   -c23 * (c4 * c5 * s6 + s4 * c6) + s23 * s5 * s6, c23 * c4 * s5 + s23 * c5,
                   c23 * k.a3_m + s23 * k.d4_m + c2 * k.a2_m, s4 * c5 * c6 + c4 * s6,
                   -s4 * c5 * s6 + c4 * c6, s4 * s5, k.d2_m + k.d3_m,
                   -s23 * c4 * c5 * c6 + s23 * s4 * s6 - c23 * s5 * c6,
                   s23 * c4 * c5 * s6 + s23 * s4 * c6 + c23 * s5 * s6, -s23 * c4 * s5 + c23 * c5,
                   -s23 * k.a3_m + c23 * k.d4_m - k.a2_m * s2}));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      return top3x4(X0(f, 1).inverse() * X0(f, 6));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.25)", {"1.25"}, "[0T1]^-1");
    e.printed_text = "[[c1, s1, 0, 0], [-s1, c1, 0, 0], [0, 0, 1, 0]]";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const Trig t = trig(s.q);
      return top3x4(rows3x4({t.c[1], t.s[1], 0, 0, -t.s[1], t.c[1], 0, 0, 0, 0, 1, 0}));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return top3x4(X0(frames(c, s), 1).inverse());
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.26)", {"1.26"}, "position column of [0T1]^-1 0T6 = 1T6");
    e.printed_text =
        "(c1wx + s1wy, -s1wx + c1wy, wz) = (c23a3 + s23d4 + c2a2, d2 + d3, -s23a3 + c23d4 - a2s2)";
    e.notation_note =
        "the extraction shows 4x6 block matrices padded with zero columns; read as the 4x4 product "
        "of (1.23) with (1.24), (1.25)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const WristPose wp = wrist_pose(c, s);
      const Trig t = trig(s.q);
      return VectorXd(Vector3d(t.c[1] * wp.w.x() + t.s[1] * wp.w.y(),
                               -t.s[1] * wp.w.x() + t.c[1] * wp.w.y(), wp.w.z()));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      return VectorXd(Vector3d(t.c23 * k.a3_m + t.s23 * k.d4_m + t.c[2] * k.a2_m, k.d2_m + k.d3_m,
                               -t.s23 * k.a3_m + t.c23 * k.d4_m - k.a2_m * t.s[2]));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.27)", {"1.27"}, "shoulder equation: element (2,4) of (1.26)");
    e.printed_text = "-s1 wx + c1 wy = d2 + d3";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const WristPose wp = wrist_pose(c, s);
      return scalar(-std::sin(s.q(0)) * wp.w.x() + std::cos(s.q(0)) * wp.w.y());
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return scalar(c.kinematics(s.l6).shoulder_offset_m());
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
}

// Thesis §1.3.2, the inverse geometric model: θ1 (two shoulder solutions) and θ3 (two elbow
// solutions), (1.28)-(1.36).
void add_section_1_3_2_theta1_and_theta3(std::vector<AuditEntry>& out) {
  out.push_back(definition("(1.28)", {"1.28"}, "polar coordinates of the wrist centre",
                           "definition: wx = ρ cos φ, wy = ρ sin φ"));
  {
    AuditEntry e =
        entry("(1.29)-(1.30)", {"1.29", "1.30"}, "θ1 equation in polar form and its two roots");
    e.printed_text = "c1 sφ - s1 cφ = (d2+d3)/ρ;  φ - θ1 = atan2((d2+d3)/ρ, ±√(1 - (d2+d3)²/ρ²))";
    e.accept = ik_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const WristPose wp = wrist_pose(c, s);
      const double d = c.kinematics(s.l6).shoulder_offset_m(), rho = std::hypot(wp.w.x(), wp.w.y());
      const double phi = std::atan2(wp.w.y(), wp.w.x()), c1 = std::cos(s.q(0)),
                   s1 = std::sin(s.q(0));
      const double root = std::sqrt(1 - d * d / (rho * rho));
      return VectorXd(Eigen::Vector2d(
          c1 * std::sin(phi) - s1 * std::cos(phi) - d / rho,
          nearest(phi - s.q(0), {std::atan2(d / rho, root), std::atan2(d / rho, -root)})));
    };
    e.reference = [](const AuditContext&, const AuditState&) {
      return VectorXd(Eigen::Vector2d::Zero());
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.31)", {"1.31"}, "θ1: the two shoulder solutions");
    e.printed_text = "θ1 = atan2(wy, wx) - atan2(d2 + d3, ±√(wx² + wy² - (d2 + d3)²))";
    e.accept = ik_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const WristPose wp = wrist_pose(c, s);
      const double d = c.kinematics(s.l6).shoulder_offset_m();
      const double root = std::sqrt(wp.w.x() * wp.w.x() + wp.w.y() * wp.w.y() - d * d),
                   phi = std::atan2(wp.w.y(), wp.w.x());
      return scalar(nearest(s.q(0), {phi - std::atan2(d, root), phi - std::atan2(d, -root)}));
    };
    e.reference = [](const AuditContext&, const AuditState&) { return scalar(0); };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose",
               "InverseKinematics.BranchLabelsMatchTheGeometryOfEachSolution"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.32)", {"1.32"}, "reach equation: element (1,4) of (1.26)");
    e.printed_text = "c1 wx + s1 wy = c23 a3 + s23 d4 + c2 a2";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const WristPose wp = wrist_pose(c, s);
      return scalar(std::cos(s.q(0)) * wp.w.x() + std::sin(s.q(0)) * wp.w.y());
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      return scalar(t.c23 * k.a3_m + t.s23 * k.d4_m + t.c[2] * k.a2_m);
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.33)", {"1.33"}, "height equation: element (3,4) of (1.26)");
    e.printed_text = "-Pz = s23 a3 - c23 d4 + a2 s2";
    e.corrected_text =
        "-wz = s23 a3 - c23 d4 + a2 s2 (the wrist centre of (1.21), as in (1.26); Pz is the tool "
        "point)";
    e.consequence =
        "none at l6 = 0, where P = w; with a tool, θ2 and θ3 solved from Pz would place the wrist "
        "centre at the tool "
        "point. The library solves for the wrist centre (1.21).";
    e.reading_note =
        "the extraction may have lost the subscript: (1.32) next to it is written with w";
    e.failure_class = FailureClass::typo;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      return scalar(-forward_kinematics_dh(c.kinematics(s.l6), s.q).translation().z());
    };
    e.corrected = [](const AuditContext& c, const AuditState& s) {
      return scalar(-wrist_pose(c, s).w.z());
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      return scalar(t.s23 * k.a3_m - t.c23 * k.d4_m + k.a2_m * t.s[2]);
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.34)-(1.35)", {"1.34", "1.35"}, "elbow equation and its constant k");
    e.printed_text =
        "a3 c3 + d4 s3 = k,  k = (wx² + wy² + wz² - a2² - a3² - d4² - (d2 + d3)²) / 2a2";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      return scalar(k.a3_m * std::cos(s.q(2)) + k.d4_m * std::sin(s.q(2)));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Vector3d w = wrist_pose(c, s).w;
      const double d = k.shoulder_offset_m();
      return scalar(
          (w.squaredNorm() - k.a2_m * k.a2_m - k.a3_m * k.a3_m - k.d4_m * k.d4_m - d * d) /
          (2 * k.a2_m));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.36)", {"1.36"}, "θ3: the two elbow solutions");
    e.printed_text = "θ3 = -atan2(a3, d4) + atan2(k, ±√(a3² + d4² - k²))";
    e.accept = ik_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Vector3d w = wrist_pose(c, s).w;
      const double d = k.shoulder_offset_m();
      const double kk =
          (w.squaredNorm() - k.a2_m * k.a2_m - k.a3_m * k.a3_m - k.d4_m * k.d4_m - d * d) /
          (2 * k.a2_m);
      const double root = std::sqrt(k.a3_m * k.a3_m + k.d4_m * k.d4_m - kk * kk),
                   off = std::atan2(k.a3_m, k.d4_m);
      return scalar(nearest(s.q(2), {-off + std::atan2(kk, root), -off + std::atan2(kk, -root)}));
    };
    e.reference = [](const AuditContext&, const AuditState&) { return scalar(0); };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose",
               "InverseKinematics.BranchLabelsMatchTheGeometryOfEachSolution"};
    out.push_back(e);
  }
}

// Thesis §1.3.2, the inverse geometric model: θ2 and θ4 from [0T3]^-1 0T6 = 3T6, (1.37)-(1.46).
void add_section_1_3_2_theta2_and_theta4(std::vector<AuditEntry>& out) {
  out.push_back(definition("(1.37)", {"1.37"}, "[0T3]^-1 0T6 = 3T6",
                           "identity; its content is checked in (1.38)"));
  {
    AuditEntry e = entry("(1.38)", {"1.38"}, "[0T3]^-1 (left factor) and 3T6 (right-hand side)");
    e.printed_text =
        "[0T3]^-1 = [[c1c23, s1c23, -s23, -c3a2], [-c1s23, -s1s23, -c23, s3a2], [-s1, c1, 0, "
        "-(d2+d3)]];  "
        "3T6 row 3 = (s4c5c6 - c4s6, -s4c5s6 + c4c6, s4c5, 0)";
    e.corrected_text =
        "3T6 row 3 = (s4c5c6 + c4s6, -s4c5s6 + c4c6, s4s5, 0), as in (1.12); the left factor is "
        "correct";
    e.consequence =
        "none: (1.39)-(1.40) use only the position column, which is right; the library's closed "
        "form uses (1.12)";
    e.failure_class = FailureClass::typo;
    auto left = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      return top3x4(rows3x4({t.c[1] * t.c23, t.s[1] * t.c23, -t.s23, -t.c[3] * k.a2_m,
                             -t.c[1] * t.s23, -t.s[1] * t.s23, -t.c23, t.s[3] * k.a2_m, -t.s[1],
                             t.c[1], 0, -(k.d2_m + k.d3_m)}));
    };
    e.printed = [left](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      const double c4 = t.c[4], s4 = t.s[4], c5 = t.c[5], s5 = t.s[5], c6 = t.c[6], s6 = t.s[6];
      const Matrix4d right = rows3x4({c4 * c5 * c6 - s4 * s6, -c4 * c5 * s6 - s4 * c6, c4 * s5,
                                      k.a3_m, s5 * c6, -s5 * s6, -c5, -k.d4_m,
                                      s4 * c5 * c6 - c4 * s6, -s4 * c5 * s6 + c4 * c6, s4 * c5, 0});
      return join({left(c, s), top3x4(right)});
    };
    e.corrected = [left](const AuditContext& c, const AuditState& s) {
      return join({left(c, s), top3x4(printed_3T6(c.kinematics(s.l6), trig(s.q)))});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      return join({top3x4(X0(f, 3).inverse()), top3x4(X0(f, 3).inverse() * X0(f, 6))});
    };
    e.tests = {"ForwardKinematics.ClosedFormEqualsDhProductAtRandomStates"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.39)-(1.40)", {"1.39", "1.40"}, "elements (1,4) and (2,4) of (1.38)");
    e.printed_text =
        "c23 (c1wx + s1wy) - s23 wz - a2 c3 = a3;  -s23 (c1wx + s1wy) - c23 wz + a2 s3 = -d4";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Vector3d w = wrist_pose(c, s).w;
      const Trig t = trig(s.q);
      const KinematicParameters k = c.kinematics(s.l6);
      const double u = t.c[1] * w.x() + t.s[1] * w.y();
      return VectorXd(Eigen::Vector2d(t.c23 * u - t.s23 * w.z() - k.a2_m * t.c[3],
                                      -t.s23 * u - t.c23 * w.z() + k.a2_m * t.s[3]));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      return VectorXd(Eigen::Vector2d(k.a3_m, -k.d4_m));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.41)-(1.43)", {"1.41", "1.42", "1.43"}, "s23, c23 and θ2");
    e.printed_text =
        "s23 = (-(a3 + a2c3) wz + (c1wx + s1wy)(a2s3 + d4)) / (wz² + (c1wx + s1wy)²), c23 = (wz "
        "(a2s3 + d4) + (a3 + a2c3)(c1wx + s1wy)) / (...), θ2 = atan2(s23, c23) - θ3";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Vector3d w = wrist_pose(c, s).w;
      const Trig t = trig(s.q);
      const KinematicParameters k = c.kinematics(s.l6);
      const double u = t.c[1] * w.x() + t.s[1] * w.y(), den = w.z() * w.z() + u * u;
      const double s23 =
          (-(k.a3_m + k.a2_m * t.c[3]) * w.z() + u * (k.a2_m * t.s[3] + k.d4_m)) / den;
      const double c23 =
          (w.z() * (k.a2_m * t.s[3] + k.d4_m) + (k.a3_m + k.a2_m * t.c[3]) * u) / den;
      return VectorXd(Vector3d(s23, c23, wrap(std::atan2(s23, c23) - s.q(2) - s.q(1))));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return VectorXd(Vector3d(std::sin(s.q(1) + s.q(2)), std::cos(s.q(1) + s.q(2)), 0));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.44)-(1.46)", {"1.44", "1.45", "1.46"}, "s4 s5, c4 s5 and θ4 (s5 > 0)");
    e.printed_text =
        "s4s5 = -s1 r13 + c1 r23;  c4s5 = c1c23 r13 + s1c23 r23 - s23 r33;  θ4 = atan2(s4s5, c4s5)";
    e.adjust = [](AuditState& s) {
      s.q(4) = 0.05 + (kPi - 0.1) * 0.5 * (1 + s.x(5));
    };  // s5 > 0: the no-flip branch
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Matrix3d r = wrist_pose(c, s).r;
      const Trig t = trig(s.q);
      const double a = -t.s[1] * r(0, 2) + t.c[1] * r(1, 2);
      const double b = t.c[1] * t.c23 * r(0, 2) + t.s[1] * t.c23 * r(1, 2) - t.s23 * r(2, 2);
      return VectorXd(Vector3d(a, b, wrap(std::atan2(a, b) - s.q(3))));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return VectorXd(
          Vector3d(std::sin(s.q(3)) * std::sin(s.q(4)), std::cos(s.q(3)) * std::sin(s.q(4)), 0));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
}

// Thesis §1.3.2, the inverse geometric model: θ5 from [0T4]^-1 0T6 = 4T6, (1.47)-(1.53).
void add_section_1_3_2_theta5(std::vector<AuditEntry>& out) {
  out.push_back(definition("(1.47)", {"1.47"}, "[0T4]^-1 0T6 = 4T6",
                           "identity; its content is checked in (1.48)"));
  {
    AuditEntry e = entry("(1.48)", {"1.48"}, "[0T4]^-1 (left factor) and 4T6 (right-hand side)");
    e.printed_text =
        "[0T4]^-1 = [[c1c23c4 - s1s4, s1c23c4 + c1s4, -s23c4, -(c4a3 + s4(d2+d3) + c4c3a2)], "
        "[-c1s23s4 - s1c4, -s1c23s4 + c1c4, s23s4, s4(a3 + c3a2) - c4(d2+d3)], [c1s23, s1s23, c23, "
        "-d4 + s3a2]];  "
        "4T6 = [[c5c6, -c5s6, s5, 0], [s6, c6, 0, 0], [-s5c6, s5s6, c5, 0]]";
    e.corrected_text =
        "entry (2,1) = -c1c23s4 - s1c4 (c23, not s23, as in row 3 of (1.54)); entry (3,4) = -d4 - "
        "s3a2";
    e.consequence =
        "none: (1.49)-(1.50) use only rows 1 and 3 of the rotation part, which are right; the "
        "library does not use (1.48)";
    e.failure_class = FailureClass::typo;
    auto build = [](const AuditContext& c, const AuditState& s, bool fixed) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      const double c1 = t.c[1], s1 = t.s[1], c3 = t.c[3], s3 = t.s[3], c4 = t.c[4], s4 = t.s[4],
                   c5 = t.c[5], s5 = t.s[5], c6 = t.c[6], s6 = t.s[6], c23 = t.c23, s23 = t.s23,
                   d = k.d2_m + k.d3_m, a2 = k.a2_m, a3 = k.a3_m, d4 = k.d4_m;
      const Matrix4d left =
          rows3x4({c1 * c23 * c4 - s1 * s4, s1 * c23 * c4 + c1 * s4, -s23 * c4,
                   -(c4 * a3 + s4 * d + c4 * c3 * a2), -c1 * (fixed ? c23 : s23) * s4 - s1 * c4,
                   -s1 * c23 * s4 + c1 * c4, s23 * s4, s4 * (a3 + c3 * a2) - c4 * d, c1 * s23,
                   s1 * s23, c23, fixed ? -d4 - s3 * a2 : -d4 + s3 * a2});
      const Matrix4d right =
          rows3x4({c5 * c6, -c5 * s6, s5, 0, s6, c6, 0, 0, -s5 * c6, s5 * s6, c5, 0});
      return join({top3x4(left), top3x4(right)});
    };
    e.printed = [build](const AuditContext& c, const AuditState& s) { return build(c, s, false); };
    e.corrected = [build](const AuditContext& c, const AuditState& s) { return build(c, s, true); };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const LinkFrames f = frames(c, s);
      return join({top3x4(X0(f, 4).inverse()), top3x4(X0(f, 4).inverse() * X0(f, 6))});
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.49)-(1.51)", {"1.49", "1.50", "1.51"}, "s5, c5 and θ5");
    e.printed_text =
        "s5 = r13 (c1c23c4 - s1s4) + r23 (s1c23c4 + c1s4) - r33 s23 c4;  c5 = r13 c1s23 + r23 "
        "s1s23 + r33 c23;  θ5 = atan2(s5, c5)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Matrix3d r = wrist_pose(c, s).r;
      const Trig t = trig(s.q);
      const double c1 = t.c[1], s1 = t.s[1], c4 = t.c[4], s4 = t.s[4];
      const double s5 = r(0, 2) * (c1 * t.c23 * c4 - s1 * s4) +
                        r(1, 2) * (s1 * t.c23 * c4 + c1 * s4) - r(2, 2) * t.s23 * c4;
      const double c5 = r(0, 2) * c1 * t.s23 + r(1, 2) * s1 * t.s23 + r(2, 2) * t.c23;
      return VectorXd(Vector3d(s5, c5, wrap(std::atan2(s5, c5) - s.q(4))));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return VectorXd(Vector3d(std::sin(s.q(4)), std::cos(s.q(4)), 0));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  out.push_back(definition("(1.52)-(1.53)", {"1.52", "1.53"},
                           "[0T5]^-1 0T6 = 5T6 and the block form of [0T5]^-1",
                           "identity and notation; the blocks are checked in (1.54)-(1.55)"));
}

// Thesis §1.3.2, the inverse geometric model: θ6 from [0T5]^-1 0T6 = 5T6 and the wrist-flip
// partner, (1.54)-(1.59).
void add_section_1_3_2_theta6_and_wrist_flip(std::vector<AuditEntry>& out) {
  {
    AuditEntry e =
        entry("(1.54)-(1.55)", {"1.54", "1.55"}, "rotation and position blocks of [0T5]^-1");
    e.printed_text =
        "0R5^-1 rows (-c1s23s5 - c5s4s1 + c23c5c1c4, s4c5c1 - s1s23s5 + c23c5s1c4, -s23c4c5 - "
        "c23s5), "
        "(-c1c23c4s5 - c1s23c5 + s1s4s5, -s1c23c4s5 - c1s4s5 - s1s23c5, s23c4s5 - c23c5), "
        "(-c1c23s4 - s1c4, -s1c23s4 + c1c4, s23s4);  "
        "P̄ = (a2(s5s3 - c3c4c5) - c5c4a3 - c5s4(d2+d3) + s5d4, a2(c5s3 + c3c4s5) + s5c4a3 + "
        "s5s4(d2+d3) + c5d4, s4c3a2 + s4a3 - c4(d2+d3))";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Trig t = trig(s.q);
      const double c1 = t.c[1], s1 = t.s[1], c3 = t.c[3], s3 = t.s[3], c4 = t.c[4], s4 = t.s[4],
                   c5 = t.c[5], s5 = t.s[5], c23 = t.c23, s23 = t.s23, d = k.d2_m + k.d3_m,
                   a2 = k.a2_m, a3 = k.a3_m, d4 = k.d4_m;
      Matrix3d R;
      R << -c1 * s23 * s5 - c5 * s4 * s1 + c23 * c5 * c1 * c4,
          s4 * c5 * c1 - s1 * s23 * s5 + c23 * c5 * s1 * c4, -s23 * c4 * c5 - c23 * s5,
          -c1 * c23 * c4 * s5 - c1 * s23 * c5 + s1 * s4 * s5,
          -s1 * c23 * c4 * s5 - c1 * s4 * s5 - s1 * s23 * c5, s23 * c4 * s5 - c23 * c5,
          -c1 * c23 * s4 - s1 * c4, -s1 * c23 * s4 + c1 * c4, s23 * s4;
      const Vector3d P(a2 * (s5 * s3 - c3 * c4 * c5) - c5 * c4 * a3 - c5 * s4 * d + s5 * d4,
                       a2 * (c5 * s3 + c3 * c4 * s5) + s5 * c4 * a3 + s5 * s4 * d + c5 * d4,
                       s4 * c3 * a2 + s4 * a3 - c4 * d);
      return join({flat(R), VectorXd(P)});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Matrix4d inv = X0(frames(c, s), 5).inverse();
      return join({flat(Matrix3d(inv.topLeftCorner<3, 3>())),
                   VectorXd(Vector3d(inv.topRightCorner<3, 1>()))});
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.56)", {"1.56"}, "s6");
    e.printed_text = "s6 = -r11 (c1c23s4 + s1c4) + r21 (-s1c23s4 + c1c4 + r31 s23 s4)";
    e.corrected_text =
        "s6 = -r11 (c1c23s4 + s1c4) + r21 (-s1c23s4 + c1c4) + r31 s23 s4 (misplaced parenthesis: "
        "r31 s23 s4 is "
        "the third term of the dot product of x6 with y4, as r32 s23 s4 is in (1.57))";
    e.consequence =
        "as printed θ6 is wrong at almost every pose; the library uses the corrected form";
    e.failure_class = FailureClass::typo;
    auto s6 = [](const AuditContext& c, const AuditState& s, bool fixed) {
      const Matrix3d r = wrist_pose(c, s).r;
      const Trig t = trig(s.q);
      const double c1 = t.c[1], s1 = t.s[1], c4 = t.c[4], s4 = t.s[4];
      if (fixed)
        return scalar(-r(0, 0) * (c1 * t.c23 * s4 + s1 * c4) +
                      r(1, 0) * (-s1 * t.c23 * s4 + c1 * c4) + r(2, 0) * t.s23 * s4);
      return scalar(-r(0, 0) * (c1 * t.c23 * s4 + s1 * c4) +
                    r(1, 0) * (-s1 * t.c23 * s4 + c1 * c4 + r(2, 0) * t.s23 * s4));
    };
    e.printed = [s6](const AuditContext& c, const AuditState& s) { return s6(c, s, false); };
    e.corrected = [s6](const AuditContext& c, const AuditState& s) { return s6(c, s, true); };
    e.reference = [](const AuditContext&, const AuditState& s) { return scalar(std::sin(s.q(5))); };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e =
        entry("(1.57)-(1.58)", {"1.57", "1.58"}, "c6 and θ6 (with s6 of the corrected (1.56))");
    e.printed_text =
        "c6 = -r12 (c1c23s4 + s1c4) + r22 (-s1c23s4 + c1c4) + r32 s23 s4;  θ6 = atan2(s6, c6)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Matrix3d r = wrist_pose(c, s).r;
      const Trig t = trig(s.q);
      const double c1 = t.c[1], s1 = t.s[1], c4 = t.c[4], s4 = t.s[4];
      const double c6 = -r(0, 1) * (c1 * t.c23 * s4 + s1 * c4) +
                        r(1, 1) * (-s1 * t.c23 * s4 + c1 * c4) + r(2, 1) * t.s23 * s4;
      const double s6 = -r(0, 0) * (c1 * t.c23 * s4 + s1 * c4) +
                        r(1, 0) * (-s1 * t.c23 * s4 + c1 * c4) + r(2, 0) * t.s23 * s4;
      return VectorXd(Eigen::Vector2d(c6, wrap(std::atan2(s6, c6) - s.q(5))));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return VectorXd(Eigen::Vector2d(std::cos(s.q(5)), 0));
    };
    e.tests = {"InverseKinematics.EverySolutionReproducesThePose"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.59)", {"1.59"}, "the wrist-flip partner solution");
    e.printed_text = "θ4' = θ4 + π, θ5' = -θ5, θ6' = θ6 + π";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      JointVector q = s.q;
      q(3) += kPi;
      q(4) = -q(4);
      q(5) += kPi;
      return top3x4(forward_kinematics_dh(c.kinematics(s.l6), q).matrix());
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return top3x4(forward_kinematics_dh(c.kinematics(s.l6), s.q).matrix());
    };
    e.tests = {"InverseKinematics.BranchLabelsMatchTheGeometryOfEachSolution"};
    out.push_back(e);
  }
}

// Thesis §1.3.3.1, the first-order kinematic model: the Jacobian, the shoulder singularity and the
// Euler-angle rates, (1.60)-(1.63).
void add_section_1_3_3_1_jacobian_singularities_and_euler_rates(std::vector<AuditEntry>& out) {
  out.push_back(definition("(1.60)-(1.61)", {"1.60", "1.61"}, "Ẋ = J(q) q̇, dX = J(q) dq",
                           "definitions of the Jacobian; its forms are checked in (1.62)-(1.72)"));
  {
    AuditEntry e = entry("§1.3.3.1", {}, "the shoulder singular factor");
    e.printed_text = "third singular factor s23 + a2 c2 + a3 c23 = 0";
    e.corrected_text =
        "d4 s23 + a2 c2 + a3 c23 = 0 (the reach 1Px of the wrist centre, (1.32)); det J = a2 (d4 "
        "c3 - a3 s3)(d4 s23 + a2 c2 + a3 c23) s5";
    e.consequence =
        "as printed the shoulder singularity is placed where the arm is regular (and the factor "
        "mixes a number with lengths); "
        "the library's singular_factors and jacobian_determinant use the corrected factor";
    e.failure_class = FailureClass::typo;
    e.computes =
        "the shoulder singular factor: at a configuration where the printed factor vanishes, the "
        "Jacobian must be singular";
    // θ2 is chosen so that the printed (or corrected) factor is zero; the compared value is
    // det J / (a2 (d4 c3 - a3 s3) s5), which is the true factor, zero iff J is singular there.
    auto residual = [](const AuditContext& c, const AuditState& s, bool fixed) {
      const KinematicParameters k = c.kinematics(s.l6);
      JointVector q = s.q;
      const double c3 = std::cos(q(2)), s3 = std::sin(q(2)), d4 = fixed ? k.d4_m : 1.0;
      // factor = c2 (d4 s3 + a2 + a3 c3) + s2 (d4 c3 - a3 s3)
      q(1) = std::atan2(-(d4 * s3 + k.a2_m + k.a3_m * c3), d4 * c3 - k.a3_m * s3);
      const double det =
          geometric_jacobian(k, q, JacobianPoint::wrist, JacobianFrame::base).determinant();
      return scalar(det / (k.a2_m * (k.d4_m * c3 - k.a3_m * s3) * std::sin(q(4))));
    };
    e.accept = ik_regular;
    e.printed = [residual](const AuditContext& c, const AuditState& s) {
      return residual(c, s, false);
    };
    e.corrected = [residual](const AuditContext& c, const AuditState& s) {
      return residual(c, s, true);
    };
    e.reference = [](const AuditContext&, const AuditState&) { return scalar(0); };
    e.tests = {"Singularities.ClosedFormDeterminantEqualsDeterminantOfTheJacobian",
               "Singularities.ThesisThirdFactorAsPrintedIsNotSingular"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.62)", {"1.62"}, "Euler-angle rates from the twist");
    e.printed_text = "Ẋ = diag(I3, E_yz^-1) (Ṗ, ω) = diag(I3, E_yz^-1) 0V_E";
    e.notation_note = "labelled E_yz; it is E_zyz of (1.63), as (1.66) writes it";
    e.accept = euler_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Eigen::Matrix<double, 6, 1> V = twist_fd(k, s.q, s.qd, 7);
      const Vector3d e3 = euler_zyz_printed(forward_kinematics_dh(k, s.q).rotation());
      return join({VectorXd(V.head<3>()),
                   VectorXd(euler_rate_matrix_printed(e3(0), e3(1)).inverse() * V.tail<3>())});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      return fd1_angles([&](double t) { return task_pose(k, s.q + t * s.qd); });
    };
    e.tolerance = 1e-7;
    e.tests = {"EulerZyz.RateMatrixMapsAngleRatesToAngularVelocity"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.63)", {"1.63"}, "E_zyz: angular velocity from the Euler-angle rates");
    e.printed_text = "E_yz(α, β, γ) = [[0, -sα, cα sβ], [0, cα, sα sβ], [1, 0, cβ]]";
    e.notation_note =
        "labelled E_yz; it is E_zyz (the thesis calls it so in (1.66), (3.58)-(3.61))";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const Vector3d a = kPi * s.x.head<3>(), ad = 2 * s.x.segment<3>(3);
      return VectorXd(euler_rate_matrix_printed(a(0), a(1)) * ad);
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const Vector3d a = kPi * s.x.head<3>(), ad = 2 * s.x.segment<3>(3);
      return VectorXd(angular_velocity_fd([&](double t) {
        const Vector3d b = a + t * ad;
        return rotation_zyz(b(0), b(1), b(2));
      }));
    };
    e.tolerance = 1e-7;
    e.tests = {"EulerZyz.RateMatrixMapsAngleRatesToAngularVelocity"};
    out.push_back(e);
  }
}

// Thesis §1.3.3.1, the first-order kinematic model: the analytic, tool and wrist Jacobians,
// (1.64)-(1.71).
void add_section_1_3_3_1_analytic_and_wrist_jacobians(std::vector<AuditEntry>& out) {
  out.push_back(definition("(1.64)-(1.65)", {"1.64", "1.65"}, "Ẋ = J(θ) θ̇ and 0V_E = 0J_E θ̇",
                           "definitions of J and 0J_E"));
  {
    AuditEntry e =
        entry("(1.66)-(1.67)", {"1.66", "1.67"}, "analytic Jacobian J = diag(I3, E_zyz^-1) 0J_E");
    e.printed_text = "Ẋ = diag(I3, E_zyz^-1) 0J_E θ̇,  J(θ) = diag(I3, E_zyz^-1) 0J_E(θ)";
    e.accept = euler_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(analytic_jacobian_printed(c.kinematics(s.l6), s.q) * s.qd);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      return fd1_angles([&](double t) { return task_pose(k, s.q + t * s.qd); });
    };
    e.tolerance = 1e-7;
    e.tests = {"AnalyticJacobian.EqualsFiniteDifferencesOfPositionAndEulerAngles"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.68)-(1.69)", {"1.68", "1.69"},
                         "tool-point Jacobian 0J_E from the wrist Jacobian 0J_6");
    e.printed_text =
        "0J_E = [[I3, -6P̂(6,E)], [0, I3]] 0J_6,  0V_E = 0V_6 + 0ω_6 × 6P(6,E), 6P(6,E) = (0, 0, "
        "l6)";
    e.corrected_text =
        "the offset must be expressed in frame 0: 0J_E = [[I3, -[0R6 (0, 0, l6)]×], [0, I3]] 0J_6, "
        "0V_E = 0V_6 + 0ω_6 × 0R6 6P(6,E)";
    e.consequence =
        "as printed the tool-point velocity is wrong whenever l6 ≠ 0 and R_06 ≠ I (a vector of "
        "frame 6 crossed with "
        "one of frame 0); the library applies the corrected shift (geometric_jacobian, "
        "JacobianPoint::tool)";
    e.failure_class = FailureClass::substantive;
    auto shifted = [](const AuditContext& c, const AuditState& s, bool fixed) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Eigen::Matrix<double, 6, 6> J6 =
          geometric_jacobian(k, s.q, JacobianPoint::wrist, JacobianFrame::base);
      const Vector3d offset6(0, 0, s.l6);
      const Vector3d offset =
          fixed ? Vector3d(forward_kinematics_dh(k, s.q).rotation() * offset6) : offset6;
      Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Identity();
      M.topRightCorner<3, 3>() = -skew(offset);
      return VectorXd(M * J6 * s.qd);
    };
    e.printed = [shifted](const AuditContext& c, const AuditState& s) {
      return shifted(c, s, false);
    };
    e.corrected = [shifted](const AuditContext& c, const AuditState& s) {
      return shifted(c, s, true);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(twist_fd(c.kinematics(s.l6), s.q, s.qd, 7));
    };
    e.tolerance = 1e-7;
    e.tests = {"GeometricJacobian.ToolPointFollowsFromWristPointByEq168"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(1.70)", {"1.70"}, "columns of the wrist Jacobian 0J_6");
    e.printed_text =
        "0J_6,i = [z_{i-1} × (O6 - O_{i-1}); z_{i-1}] for i = 2..6, z_{i-1} = 0R_{i-1} (0, 0, 1)";
    e.corrected_text =
        "with the modified-DH frames of Table 1.1 joint i turns about z_i through O_i: 0J_6,i = "
        "[z_i × (O6 - O_i); z_i], i = 1..6";
    e.consequence =
        "(1.70) is Spong's standard-DH formula; on the modified-DH frames of (1.2) it gives the "
        "Jacobian of another arm "
        "(columns 2-6 wrong). The library uses the corrected columns (checked against KDL and "
        "finite differences)";
    e.reading_note =
        "column 1 is not given by the printed range i = 2..6; the literal form uses the same "
        "formula with z0, O0";
    e.failure_class = FailureClass::substantive;
    auto columns = [](const AuditContext& c, const AuditState& s, bool fixed) {
      const LinkFrames f = frames(c, s);
      const Vector3d O6 = f.X_06().translation();
      Eigen::Matrix<double, 6, 6> J;
      for (int i = 1; i <= 6; ++i) {
        const Matrix4d F = X0(f, fixed ? i : i - 1);
        const Vector3d z = F.block<3, 1>(0, 2), O = F.block<3, 1>(0, 3);
        J.col(i - 1) << z.cross(O6 - O), z;
      }
      return VectorXd(J * s.qd);
    };
    e.printed = [columns](const AuditContext& c, const AuditState& s) {
      return columns(c, s, false);
    };
    e.corrected = [columns](const AuditContext& c, const AuditState& s) {
      return columns(c, s, true);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(twist_fd(c.kinematics(s.l6), s.q, s.qd, 6));
    };
    e.tolerance = 1e-7;
    e.tests = {"GeometricJacobian.EqualsFiniteDifferencesOfForwardKinematics",
               "KdlOracle.WristPointJacobianAgreesWithTheOracleJacobianAtFrameSix"};
    out.push_back(e);
  }
  out.push_back(definition("(1.71)", {"1.71"}, "0J_6 = [0J_6,1 ... 0J_6,6]",
                           "notation: the columns of (1.70) side by side"));
}

// Thesis §1.3.3.2, the second-order kinematic model, (1.72)-(1.73), and its remark.
void add_section_1_3_3_2_second_order_kinematics(std::vector<AuditEntry>& out) {
  {
    AuditEntry e =
        entry("(1.72)", {"1.72"}, "second-order kinematics Ẍ = J q̈ + J̇ q̇ (J̇ = dJ/dt, (1.73))");
    e.printed_text = "Ẍ = J q̈ + J̇ q̇";
    e.accept = euler_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const VectorXd Jdot_qd = fd1(
          [&](double t) { return VectorXd(analytic_jacobian_printed(k, s.q + t * s.qd) * s.qd); });
      return VectorXd(analytic_jacobian_printed(k, s.q) * s.qdd + Jdot_qd);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      return fd2_angles(
          [&](double t) { return task_pose(k, s.q + t * s.qd + 0.5 * t * t * s.qdd); });
    };
    e.tolerance = 1e-5;
    e.tests = {"GeometricJacobian.JdotQdotIsTheAccelerationAtZeroJointAcceleration"};
    out.push_back(e);
  }
  out.push_back(definition("(1.73)", {"1.73"}, "J̇(q, q̇) = dJ/dt",
                           "definition; used (by finite differences) in the audit of (1.72)"));
  {
    AuditEntry e;
    e.id = "§1.3.3.2 remark";
    e.chapter = "1";
    e.kind = EntryKind::text;
    e.computes = "cross-reference of the remark after (1.73)";
    e.printed_text = "« Le terme J̇ q̇ de l'équation (1.61) »";
    e.corrected_text = "(1.72): J̇ q̇ appears in (1.72), not in (1.61)";
    e.reason = "a wrong cross-reference, found by reading";
    e.failure_class = FailureClass::typo;
    out.push_back(e);
  }
}

// Thesis §1.3.4, the inverse kinematic model, (1.74)-(1.76).
void add_section_1_3_4_inverse_kinematic_model(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(1.74)-(1.75)", {"1.74", "1.75"},
                         "inverse kinematic model q̇ = J^-1 Ẋ = J^+ Ẋ (regular square J)");
    e.printed_text = "q̇ = J^-1(q) Ẋ;  q̇ = J^+(q) Ẋ";
    e.accept = [](const AuditContext& c, const AuditState& s) {
      return euler_regular(c, s) &&
             std::abs(geometric_jacobian(c.kinematics(s.l6), s.q).determinant()) > 1e-3;
    };
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Eigen::Matrix<double, 6, 6> J = analytic_jacobian_printed(k, s.q);
      const VectorXd Xd = fd1_angles([&](double t) { return task_pose(k, s.q + t * s.qd); });
      return join({VectorXd(J.inverse() * Xd), VectorXd(pseudo_inverse(J) * Xd)});
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      return join({VectorXd(s.qd), VectorXd(s.qd)});
    };
    e.tolerance = 1e-6;
    e.tests = {"DifferentialInverse.PseudoInverseEqualsEq176ForRegularJacobians"};
    out.push_back(e);
  }
  {
    AuditEntry e =
        entry("(1.76)", {"1.76"}, "pseudo-inverse of the selected Jacobian S J used by (3.18)");
    e.printed_text = "J^+ = (J^T J)^-1 J^T";
    e.corrected_text =
        "the Moore-Penrose pseudo-inverse (SVD); for S J with S a 0/1 selection, (S J)^+ = B^T (B "
        "B^T)^-1 S' with "
        "B = S' J the selected rows (full row rank). (1.76) is the pseudo-inverse only for J of "
        "full column rank";
    e.consequence =
        "(S J)^T (S J) is singular whenever S selects fewer than six rows, so (1.76) does not "
        "exist for the (S J)^+ of "
        "(3.18), (3.20), (3.53); the library uses the SVD (pseudo_inverse) and B^T (B B^T)^-1 in "
        "the controller";
    e.failure_class = FailureClass::substantive;
    e.accept = [](const AuditContext& c, const AuditState& s) {
      return std::abs(geometric_jacobian(c.kinematics(s.l6), s.q).determinant()) > 1e-3;
    };
    auto selected = [](const AuditContext& c, const AuditState& s, int& row) {
      row = std::min(5, static_cast<int>(3 * (s.x(0) + 1)));
      Eigen::Matrix<double, 6, 6> SJ = geometric_jacobian(c.kinematics(s.l6), s.q);
      SJ.row(row).setZero();
      return SJ;
    };
    e.printed = [selected](const AuditContext& c, const AuditState& s) {
      int row = 0;
      const Eigen::Matrix<double, 6, 6> SJ = selected(c, s, row);
      return flat(Eigen::Matrix<double, 6, 6>((SJ.transpose() * SJ).inverse() * SJ.transpose()));
    };
    e.corrected = [selected](const AuditContext& c, const AuditState& s) {
      int row = 0;
      const Eigen::Matrix<double, 6, 6> SJ = selected(c, s, row);
      Eigen::Matrix<double, 5, 6> B;
      for (int i = 0, r = 0; i < 6; ++i)
        if (i != row) B.row(r++) = SJ.row(i);
      const Eigen::Matrix<double, 6, 5> Bp = B.transpose() * (B * B.transpose()).inverse();
      Eigen::Matrix<double, 6, 6> P = Eigen::Matrix<double, 6, 6>::Zero();
      for (int i = 0, r = 0; i < 6; ++i)
        if (i != row) P.col(i) = Bp.col(r++);
      return flat(P);
    };
    e.reference = [selected](const AuditContext& c, const AuditState& s) {
      int row = 0;
      return flat(Eigen::MatrixXd(pseudo_inverse(selected(c, s, row))));
    };
    e.tolerance = 1e-8;
    e.tests = {"DifferentialInverse.PseudoInverseEqualsEq176ForRegularJacobians",
               "DifferentialInverse.PseudoInverseSatisfiesPenroseConditionsAtASingularity"};
    out.push_back(e);
  }
}

}  // namespace

std::vector<AuditEntry> chapter1_entries() {
  std::vector<AuditEntry> out;
  add_section_1_3_1_forward_kinematics(out);
  add_section_1_3_1_euler_angles(out);
  add_section_1_3_2_wrist_centre_and_shoulder_equation(out);
  add_section_1_3_2_theta1_and_theta3(out);
  add_section_1_3_2_theta2_and_theta4(out);
  add_section_1_3_2_theta5(out);
  add_section_1_3_2_theta6_and_wrist_flip(out);
  add_section_1_3_3_1_jacobian_singularities_and_euler_rates(out);
  add_section_1_3_3_1_analytic_and_wrist_jacobians(out);
  add_section_1_3_3_2_second_order_kinematics(out);
  add_section_1_3_4_inverse_kinematic_model(out);
  return out;
}

}  // namespace puma::equation_audit
