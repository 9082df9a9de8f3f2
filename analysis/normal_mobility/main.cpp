// normal_mobility: where in the workspace the thesis' Euclidean (S J_c)^+ DNL law loses the
// force direction (mu <= 0, proofs/hybrid_control.md section 7), for a surface normal along the
// tool axis; and (--place-sphere) the deterministic search for the sphere placement of the
// reference 3-D runs. The computations are pose_mobility.hpp and sphere_placement.hpp; this file
// declares the options and writes the files (report.hpp).
// Exit status: 0 when it ran (whatever it found), 2 on bad usage or input, 3 on an internal
// error.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "output.hpp"
#include "pose_mobility.hpp"
#include "program_options.hpp"
#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/model/model.hpp"
#include "report.hpp"
#include "sphere_placement.hpp"

namespace fs = std::filesystem;

namespace {

using puma::analysis::InputError;
constexpr double kDegToRad = std::numbers::pi / 180;

struct Options {
  puma::normal_mobility::SampleStudyOptions study;
  puma::normal_mobility::SliceOptions slice;
  puma::normal_mobility::PlacementSearchOptions placement;
  bool place_sphere = false;
  double tool_length_m = 0.1;
  fs::path out = "reports/normal_mobility";
  std::string model_file;
};

const char* kDescription =
    "The force-loop mobility mu = (J_n N)(N^T A^-1 J_n^T) of the thesis' Euclidean (S J_c)^+\n"
    "DNL law (proofs/hybrid_control.md section 7) for a surface normal along the tool axis z_E\n"
    "(compliance frame c = E, the 3-D control coordinates), with the true inertia including the\n"
    "rotor inertias: the fraction of random in-limit poses with mu <= 0 and its 95 % Wilson\n"
    "interval, and a map over (theta2, theta3) inside their limits on a grid with theta1,\n"
    "theta4, theta5, theta6 fixed by --slice (the default slice passes through the contact pose\n"
    "of the reference sphere task, marked on the figure).\n"
    "Writes into the output folder: normal_mobility.json (format puma560-normal-mobility/1),\n"
    "normal_mobility.md, mobility_map.svg.\n"
    "--place-sphere: instead, searches --candidates sphere placements (centre on a 1 cm grid,\n"
    "radius 0.10-0.20 m, u0 and v0 in whole degrees; the path extent, durations and the\n"
    "approach relative to the contact frame are the old reference sphere task's) for the one\n"
    "whose contact path keeps mu >= 0.2 J_n A^-1 J_n^T and mu >= 1.0e-2 /kg at every sample\n"
    "with the largest margin (the smaller of the two as multiples of their thresholds), among\n"
    "those reachable inside the joint limits with sigma_min >= 0.04, limit margin >= 10 deg,\n"
    "|sin beta| >= sin 20 deg, the sphere clear of the base axis by 0.2 m; prints it with its\n"
    "scenario task block and writes placement.json (puma560-sphere-placement/1) into the\n"
    "output folder.\n";

// Four angles in degrees, each within +-360.
CLI::Validator four_angles_deg() {
  return {[](std::string& v) -> std::string {
            const std::vector<std::string> items = puma::analysis::split_list(v);
            bool ok = items.size() == 4;
            for (std::size_t k = 0; ok && k < 4; ++k) {
              std::string item = items[k];
              ok = puma::analysis::number_in({.lo = -360, .hi = 360})(item).empty();
            }
            if (ok) return "";
            return "expects four angles in degrees T1,T4,T5,T6 within +-360, got '" +
                   puma::printable(v) + "'";
          },
          ""};
}

Options parse_options(int argc, char** argv) {
  namespace pa = puma::analysis;
  Options o;
  // Default slice: through the contact pose of the reference sphere task
  // (scenarios/sphere_*.json, the IK of the contact point at t = 2 s, rounded to degrees).
  o.slice.theta1_rad = 45 * kDegToRad;
  o.slice.theta4_rad = 154 * kDegToRad;
  o.slice.theta5_rad = 17 * kDegToRad;
  o.slice.theta6_rad = -103 * kDegToRad;
  o.slice.mark = Eigen::Vector2d(-82 * kDegToRad, 182 * kDegToRad);
  o.slice.mark_label = "reference sphere contact pose (-82, 182) deg";
  std::uint64_t seed = o.study.seed;
  int threads = o.study.threads;
  pa::ProgramApp app("normal_mobility", kDescription,
                     {.exit_statuses = {.ran = "(whatever it found)", .bad_input = "input"}});
  pa::add_out_option(app, o.out);
  pa::add_samples_option(app, o.study.samples, 1, 100'000'000, "random in-limit poses");
  pa::add_seed_option(app, seed);
  pa::add_threads_option(app, threads, 256);
  pa::add_integer_option(app, "--grid", o.slice.grid, 2, 2000, "N", "cells a side of the map");
  pa::add_value_option(
      app,
      {.name = "--slice",
       .placeholder = "T1,T4,T5,T6",
       .help = "theta1, theta4, theta5, theta6 of the map",
       .range = "degrees, each within +-360",
       .default_text = "45,154,17,-103",
       .check = four_angles_deg()},
      [&o](const std::string& v) {
        const std::vector<std::string> a = pa::split_list(v);
        o.slice.theta1_rad = pa::to_number(a[0]) * kDegToRad;
        o.slice.theta4_rad = pa::to_number(a[1]) * kDegToRad;
        o.slice.theta5_rad = pa::to_number(a[2]) * kDegToRad;
        o.slice.theta6_rad = pa::to_number(a[3]) * kDegToRad;
        o.slice.mark.reset();  // the reference contact pose is not on another slice
      });
  pa::add_number_option(app, "--tool", o.tool_length_m,
                        {.lo = 0, .hi = 1, .what = "a length", .unit = "m"}, "L6",
                        "the tool length l6, the scenarios'");
  pa::add_model_option(app, o.model_file);
  app.add_flag("--place-sphere", o.place_sphere, "searches the sphere placement instead");
  pa::add_integer_option(app, "--candidates", o.placement.candidates, 1, 10'000'000, "N",
                         "sphere placements --place-sphere searches");
  pa::parse(app, argc, argv);
  o.study.seed = o.placement.seed = seed;
  o.study.threads = o.slice.threads = o.placement.threads = threads;
  return o;
}

int run_placement(const Options& o, const puma::Model& model) {
  using namespace puma::normal_mobility;
  // The old placement: the base whose path extent, durations and approach (relative to the
  // contact frame) every candidate keeps, and the comparison.
  puma::SphereTaskParameters base = old_sphere_task();
  base.tool_length_m = o.tool_length_m;
  fmt::print(stderr, "normal_mobility: searching {} sphere placements\n", o.placement.candidates);
  const PlacementSearch s = place_sphere(model, base, o.placement);
  const SpherePathMobility old_path = sphere_path_mobility(model, base, 0.01);
  puma::analysis::write_file(o.out / "placement.json", placement_json(s, old_path, base));
  std::cout << placement_text(s, old_path);
  return 0;
}

int run(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  const puma::Model model = puma::analysis::load_model(o.model_file);
  puma::analysis::create_output_folder(o.out);
  if (o.place_sphere) return run_placement(o, model);
  puma::DynamicModel dm = puma::dynamic_model(model);
  dm.kinematics = puma::kinematic_parameters(model, o.tool_length_m);
  puma::normal_mobility::MapResults r;
  r.model_origin = model.origin;
  r.tool_length_m = o.tool_length_m;
  r.study = puma::normal_mobility::run_sample_study(dm, o.study);
  r.slice = puma::normal_mobility::run_slice_map(dm, o.slice);
  const auto files = puma::normal_mobility::write_outputs(r, o.out);
  std::cout << puma::normal_mobility::summary_text(r);
  fmt::print(stderr, "normal_mobility: wrote {} files into {}\n", files.size(), o.out.string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main_refusing_settings("normal_mobility",
                                                    [&] { return run(argc, argv); });
}
