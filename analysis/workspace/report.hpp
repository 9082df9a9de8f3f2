// The workspace results as files: workspace.json (format "puma560-workspace/1", the one
// source of truth), the convergence table as CSV, boundary meshes as OFF and PLY, and the
// one-screen summary. Pure functions of the Result: no clock, no thread count, no paths, so
// a rerun with any --threads writes byte-identical files.
#pragma once

#include <string>
#include <vector>

#include "puma560/kinematics/kinematic_parameters.hpp"
#include "workspace.hpp"

namespace puma::workspace {

inline constexpr const char* kFormat = "puma560-workspace/1";

// `files` lists the other files written beside it (names relative to the output folder).
std::string result_json(const Result& r, const KinematicParameters& p,
                        const std::vector<std::string>& files);

// study,level,samples,points,value,hull,relative_change,relative_error,reference
std::string convergence_csv(const Result& r);

std::string mesh_off(const TriangleMesh& m);
std::string mesh_ply(const TriangleMesh& m);  // ASCII PLY

// The summary printed on stdout.
std::string summary_text(const Result& r);

}  // namespace puma::workspace
