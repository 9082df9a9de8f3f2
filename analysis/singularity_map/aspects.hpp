// The aspects' IK branch labels, and the non-cuspidality check (issue 6, items 2 and 3).
//
// An aspect of the joint-limit box is a connected component of the box minus the singular
// set det J = 0 (Chablat & Wenger 1998). det J = a2 * elbow * shoulder * s5 splits into an
// arm part in (theta2, theta3) (the faces of arrangement.hpp) and the wrist factor s5 in
// theta5 alone; theta1, theta4, theta6 do not enter it and their limit ranges are
// intervals, so the aspects are (face) x (interval of theta5 between zeros of s5).
// A manipulator is non-cuspidal when no aspect holds two IK solutions of one pose.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arrangement.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"

namespace puma::singularity_map {

struct ArmLabel {
  Shoulder shoulder = Shoulder::left;
  Elbow elbow = Elbow::up;
  bool operator==(const ArmLabel&) const = default;
};
std::string to_string(const ArmLabel& l);  // "left/up"

// The label the factors' signs give by the definitions in inverse_kinematics.hpp:
// shoulder left <=> 1Px = shoulder factor > 0; elbow up <=> sign(1Px) sign(elbow) < 0.
ArmLabel label_from_factors(double shoulder_factor_m, double elbow_factor_m) noexcept;

// The branch the analytic IK gives to configuration q: FK, IK (no limits), and the label
// of the solution that reproduces q (every joint within 1e-9 rad modulo 2 pi). nullopt
// when no solution does (q singular, or an IK fault).
std::optional<IkBranch> ik_branch_of(const KinematicParameters& p, const JointVector& q_rad);

// Point location among the faces' polygons (double precision, even-odd rule with holes),
// safe to call from many threads. Points within rounding of an edge may go either way.
class FaceLocator {
 public:
  explicit FaceLocator(const std::vector<ArrangementFace>& faces);
  int locate(const Eigen::Vector2d& x) const noexcept;  // face index, -1 in none

 private:
  struct Box {
    double x0, x1, y0, y1;
  };
  const std::vector<ArrangementFace>& faces_;
  std::vector<Box> bounds_;
};

// The theta5 limit range split at the zeros of s5 (k pi), each piece with its wrist label.
struct WristInterval {
  double theta5_min_rad = 0, theta5_max_rad = 0;
  Wrist wrist = Wrist::no_flip;  // no_flip where s5 > 0
};
std::vector<WristInterval> wrist_intervals(const KinematicParameters& p);
int wrist_interval_of(const std::vector<WristInterval>& w,
                      double theta5_rad) noexcept;  // -1 if none

// Labels of each face: by the IK at its interior point (with a generic wrist), and by the
// signs of the factors there.
struct FaceLabel {
  ArmLabel ik;
  ArmLabel from_factors;
  int pattern = 0;        // sign_pattern() at the interior point
  bool ik_found = false;  // ik_branch_of found the configuration
};
std::vector<FaceLabel> label_faces(const KinematicParameters& p,
                                   const std::vector<ArrangementFace>& faces);

// Labels constant inside each face: random configurations inside the limits, each located
// in a face, its IK label compared with the face's.
struct LabelConstancy {
  std::vector<std::int64_t> samples, mismatches;  // per face
  std::int64_t unlocated = 0;                     // on an edge at double precision
  std::int64_t near_singular = 0;                 // skipped: a factor below 1e-9 m
  std::int64_t ik_failures = 0;                   // ik_branch_of found nothing
};
LabelConstancy check_label_constancy(const KinematicParameters& p,
                                     const std::vector<ArrangementFace>& faces,
                                     const std::vector<FaceLabel>& labels, int samples,
                                     std::uint64_t seed, int threads);

struct CuspidalityCheck {
  std::int64_t poses = 0;    // FK images of random configurations inside the limits
  std::int64_t generic = 0;  // every solution at least 1e-6 from each singular factor
  std::array<std::int64_t, 9> in_limit_solutions{};  // histogram over generic poses
  std::int64_t violations = 0;  // generic poses with two in-limit solutions in one aspect
  int max_in_one_aspect = 0;
  JointVector first_violation_q = JointVector::Zero();
  std::int64_t generating_recovered = 0;     // the sampled configuration is an in-limit solution
  std::int64_t label_mismatches = 0;         // a solution's IK branch differs from its face's label
  std::int64_t unlocated = 0;                // a solution in no face (rounding at an edge)
  std::vector<std::int64_t> aspect_reached;  // per aspect (face * wrist intervals + wrist)
  std::int64_t theta6_double_cover = 0;      // in-limit solutions whose theta6 +- 2 pi is also in
                                             // limits (the same posture: not counted twice)
  // Without joint limits (the torus): the 8 aspects are the 8 sign patterns of
  // (shoulder, elbow, s5) (see analysis/README.md); each generic pose should have
  // 8 solutions, one in each.
  std::int64_t torus_generic = 0, torus_eight = 0, torus_violations = 0;
  bool non_cuspidal() const noexcept { return violations == 0 && torus_violations == 0; }
};
CuspidalityCheck check_non_cuspidality(const KinematicParameters& p,
                                       const std::vector<ArrangementFace>& faces,
                                       const std::vector<FaceLabel>& labels, int samples,
                                       std::uint64_t seed, int threads);

}  // namespace puma::singularity_map
