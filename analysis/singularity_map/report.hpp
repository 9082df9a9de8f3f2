// The files singularity_map writes and its one-screen summary, all from MapResults.
//   singularity_map.json   format "puma560-singularity-map/1": every number of the run
//   curves.csv             the singular curve polylines (piece, kind, branch, theta2, theta3)
//   aspect_map.svg         the (theta2, theta3) map: curves, aspects, labels, areas
//   cartesian_section.svg  the (rho, z) section of the Cartesian images
//   <surface>.off          shoulder_cylinder, elbow_sphere_stretched, elbow_sphere_folded
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "singularity_map.hpp"

namespace puma::singularity_map {

inline constexpr const char* kFormat = "puma560-singularity-map/1";

// Verdicts derived from the results (also in the JSON).
struct Verdicts {
  // Worst mismatch below 1e-13 of Hadamard's bound (about 500 eps): the relative mismatch
  // grows as 1/|det J| near the singular set, where a numeric determinant is only good to a
  // few eps of that bound, so it is reported but not judged.
  bool determinant_matches = false;
  bool refinement_stable = false;  // same face count at every tolerance, areas within bounds
  bool grid_agrees = false;
  bool labels_constant = false;  // no mismatch, and IK and factor labels agree per face
  bool non_cuspidal = false;
};
Verdicts verdicts(const MapResults& r);

std::string results_json(const MapResults& r);
std::string curves_csv(const MapResults& r);
std::string summary_text(const MapResults& r);

// Writes every file into `dir` (created if missing); returns the paths written.
// Throws std::runtime_error when a file cannot be written.
std::vector<std::filesystem::path> write_outputs(const MapResults& r,
                                                 const std::filesystem::path& dir);

}  // namespace puma::singularity_map
