// The two figures, written as SVG text from the computed results (no recomputation):
// the (theta2, theta3) map with the singular curves and the aspects, and the (rho, z)
// section of the Cartesian images.
#pragma once

#include <string>
#include <vector>

#include "arrangement.hpp"
#include "aspects.hpp"
#include "cartesian_images.hpp"
#include "singular_curves.hpp"

namespace puma::singularity_map {

std::string aspect_map_svg(const JointBox& box, const SingularCurves& curves,
                           const std::vector<ArrangementFace>& faces,
                           const std::vector<FaceLabel>& labels);

std::string cartesian_section_svg(const std::vector<SingularSurface>& surfaces);

}  // namespace puma::singularity_map
