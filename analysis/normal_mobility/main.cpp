// normal_mobility: where in the workspace the thesis' Euclidean (S J_c)^+ DNL law loses the
// force direction (mu <= 0, proofs/hybrid_control.md section 7), for a surface normal along the
// tool axis; and (--place-sphere) the deterministic search for the sphere placement of the
// reference 3-D runs. The computations are pose_mobility.hpp and sphere_placement.hpp; this file
// parses options and writes the files (report.hpp).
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

const char* kHelp =
    "usage: normal_mobility [--out DIR] [--samples N] [--seed S] [--threads T] [--grid N]\n"
    "                       [--slice T1,T4,T5,T6] [--tool L6] [--model FILE]\n"
    "       normal_mobility --place-sphere [--candidates N] [--seed S] [--threads T] [--out DIR]\n"
    "\n"
    "The force-loop mobility mu = (J_n N)(N^T A^-1 J_n^T) of the thesis' Euclidean (S J_c)^+\n"
    "DNL law (proofs/hybrid_control.md section 7) for a surface normal along the tool axis z_E\n"
    "(compliance frame c = E, the 3-D control coordinates), with the true inertia including the\n"
    "rotor inertias: the fraction of N random in-limit poses (default 100000) with mu <= 0 and "
    "its\n"
    "95 % Wilson interval, and a map over (theta2, theta3) inside their limits on an N x N grid\n"
    "(default 120) with theta1, theta4, theta5, theta6 fixed by --slice (degrees; default\n"
    "45,154,17,-103, the slice through the contact pose of the reference sphere task, marked on\n"
    "the figure). --tool L6 (default 0.1 m, the scenarios').\n"
    "Writes into DIR (default reports/normal_mobility): normal_mobility.json (format\n"
    "puma560-normal-mobility/1), normal_mobility.md, mobility_map.svg.\n"
    "--place-sphere: instead, searches N candidate sphere placements (default 20000; centre on a\n"
    "1 cm grid, radius 0.10-0.20 m, u0 and v0 in whole degrees; the path extent, durations and\n"
    "the approach relative to the contact frame are the old reference sphere task's) for\n"
    "the one whose contact path keeps mu >= 0.2 J_n A^-1 J_n^T and mu >= 1.0e-2 /kg at every\n"
    "sample with the largest margin (the smaller of the two as multiples of their thresholds),\n"
    "among those reachable inside the joint limits with sigma_min >= 0.04, limit margin >=\n"
    "10 deg, |sin beta| >= sin 20 deg, the sphere clear of the base axis by 0.2 m; prints it with\n"
    "its scenario task block and writes DIR/placement.json (puma560-sphere-placement/1).\n"
    "--seed S (default 1), --threads T (default 2; the results do not depend on T).\n"
    "Exit status: 0 when it ran (whatever it found), 2 on bad usage or input, 3 on an internal\n"
    "error.\n";

void parse_slice(const std::string& v, puma::normal_mobility::SliceOptions& s) {
  std::stringstream in(v);
  std::string item;
  double a[4];
  int k = 0;
  while (std::getline(in, item, ',')) {
    const std::optional<double> x = puma::analysis::parse_finite_number(item);
    if (!x || k >= 4 || std::abs(*x) > 360) k = 5;
    if (k >= 4) break;
    a[k++] = *x;
  }
  if (k != 4)
    throw InputError("--slice expects four angles in degrees T1,T4,T5,T6 within +-360, got '" +
                     puma::printable(v) + "'");
  s.theta1_rad = a[0] * kDegToRad;
  s.theta4_rad = a[1] * kDegToRad;
  s.theta5_rad = a[2] * kDegToRad;
  s.theta6_rad = a[3] * kDegToRad;
}

Options parse_options(int argc, char** argv) {
  using puma::analysis::parse_integer_in;
  Options o;
  // Default slice: through the contact pose of the reference sphere task
  // (scenarios/sphere_*.json, the IK of the contact point at t = 2 s, rounded to degrees).
  o.slice.theta1_rad = 45 * kDegToRad;
  o.slice.theta4_rad = 154 * kDegToRad;
  o.slice.theta5_rad = 17 * kDegToRad;
  o.slice.theta6_rad = -103 * kDegToRad;
  o.slice.mark = Eigen::Vector2d(-82 * kDegToRad, 182 * kDegToRad);
  o.slice.mark_label = "reference sphere contact pose (-82, 182) deg";
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--out") {
          o.out = value();
        } else if (a == "--samples") {
          o.study.samples = static_cast<int>(parse_integer_in(a, value(), 1, 100000000));
        } else if (a == "--seed") {
          o.study.seed = o.placement.seed = puma::analysis::parse_seed(value());
        } else if (a == "--threads") {
          o.study.threads = o.slice.threads = o.placement.threads =
              static_cast<int>(parse_integer_in(a, value(), 1, 256));
        } else if (a == "--grid") {
          o.slice.grid = static_cast<int>(parse_integer_in(a, value(), 2, 2000));
        } else if (a == "--slice") {
          parse_slice(value(), o.slice);
          o.slice.mark.reset();  // the reference contact pose is not on another slice
        } else if (a == "--tool") {
          const std::string v = value();
          const std::optional<double> t = puma::analysis::parse_finite_number(v);
          if (!t || *t < 0 || *t > 1)
            throw InputError("--tool expects a length in [0, 1] m, got '" + puma::printable(v) +
                             "'");
          o.tool_length_m = *t;
        } else if (a == "--model") {
          o.model_file = value();
        } else if (a == "--place-sphere") {
          o.place_sphere = true;
        } else if (a == "--candidates") {
          o.placement.candidates = static_cast<int>(parse_integer_in(a, value(), 1, 10000000));
        } else {
          return false;
        }
        return true;
      });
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
  return puma::analysis::run_main("normal_mobility", [&] {
    try {
      return run(argc, argv);
    } catch (const puma::ModelError& e) {
      throw InputError(e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  });
}
