// Figures of the workspace results, written directly (no plotting program needed): SVG for
// sections, maps and the convergence plot, PNG (uncompressed deflate) for the maps.
// Deterministic byte for byte.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "workspace.hpp"

namespace puma::workspace {

// A section: (a subset of) its points, its alpha-shape boundary, and its analytic boundary
// circles when it has them.
std::string section_svg(const Section& s);

// A map with a colour bar from lo to hi (NaN cells blank).
std::string map_svg(const Map& m, const std::string& title, const std::string& colour_label,
                    double lo, double hi);
std::vector<std::uint8_t> map_png(const Map& m, double lo, double hi, int pixels_per_cell);

// |relative change| between levels against the sample count, log-log, one line per study.
std::string convergence_svg(const Result& r);

}  // namespace puma::workspace
