// Item 4 of issue 6: the Cartesian images of the arm singularities, as triangle meshes of
// wrist-centre positions (frame 0, metres).
//  - shoulder: 1Px = 0 puts the wrist centre on the cylinder rho = |d2 + d3| about z0
//    (in frame 1 the wrist centre is (1Px, d2 + d3, .)). The mesh is the image of
//    (theta1 over its limits) x (the shoulder curve pieces inside the box).
//  - elbow: |p_0W|^2 = P^2 + (d2 + d3)^2 (the IK's (1.34)), and at E = 0, |P| = |a2 +- r|:
//    the wrist centre lies on a sphere about the shoulder (the base origin, where axes 1
//    and 2 meet), radius sqrt((a2 + r)^2 + (d2+d3)^2) stretched, sqrt((a2 - r)^2 + (d2+d3)^2)
//    folded. The mesh is the image of (theta1, theta2) over their limits when that elbow
//    line is inside the theta3 limits, else over the whole torus (flagged).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "singular_curves.hpp"

namespace puma::singularity_map {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};
// Object File Format: "OFF", comment lines, "V F 0", vertices, "3 i j k" faces.
std::string to_off(const Mesh& m, const std::vector<std::string>& comments);

struct SingularSurface {
  std::string name;   // shoulder_cylinder, elbow_sphere_stretched, elbow_sphere_folded
  std::string shape;  // cylinder (about z0) or sphere (about the base origin)
  double radius_m = 0;
  bool within_limits = true;  // image of the joint-limit box (else of the whole torus)
  Mesh mesh;
  double max_deviation_m = 0;  // max over vertices of |distance to axis or centre - radius|
  double z_min_m = 0, z_max_m = 0;
  // The image of the curve in the (rho, z) half-plane at theta1 = 0, for the section plot.
  std::vector<std::vector<Eigen::Vector2d>> section;
};

// theta1_steps and curve_points (>= 2) set the mesh resolution.
std::vector<SingularSurface> cartesian_images(const KinematicParameters& p,
                                              const SingularCurves& curves, int theta1_steps = 64,
                                              int curve_points = 120);

}  // namespace puma::singularity_map
