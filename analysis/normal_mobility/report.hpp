// The outputs of normal_mobility, rendered from the computed results (no recomputation):
// normal_mobility.json (format puma560-normal-mobility/1), normal_mobility.md, the slice figure
// mobility_map.svg; and for --place-sphere, placement.json (puma560-sphere-placement/1) with
// the scenario `task` block of the chosen placement, and a text summary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "pose_mobility.hpp"
#include "sphere_placement.hpp"

namespace puma::normal_mobility {

struct MapResults {
  std::string model_origin;
  double tool_length_m = 0;
  SampleStudy study;
  SliceMap slice;
};

std::string results_json(const MapResults& r);
std::string results_markdown(const MapResults& r);
std::string slice_svg(const SliceMap& m);
std::string summary_text(const MapResults& r);

// Writes normal_mobility.json, normal_mobility.md and mobility_map.svg into `out`; returns
// the paths written.
std::vector<std::filesystem::path> write_outputs(const MapResults& r,
                                                 const std::filesystem::path& out);

// The sphere task as the `task` block of a scenario file (lib/puma560/scenario's canonical form).
std::string task_block_json(const SphereTaskParameters& p);
std::string placement_json(const PlacementSearch& s, const SpherePathMobility& old_placement,
                           const SphereTaskParameters& old_task);
std::string placement_text(const PlacementSearch& s, const SpherePathMobility& old_placement);

}  // namespace puma::normal_mobility
