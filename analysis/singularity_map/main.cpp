// singularity_map: the singular loci of the PUMA 560 (issue 6). Checks the closed form of
// det J, builds the arrangement of the singular curves in the (theta2, theta3) joint-limit
// box with CGAL, counts and labels the aspects, cross-checks them on a grid, checks
// non-cuspidality, and exports the Cartesian images. Everything is in singularity_map.hpp;
// this file parses options and writes the files (report.hpp).
// Exit status: 0 when it ran (whatever the verdicts), 2 on bad usage or input, 3 on an
// internal error.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "output.hpp"
#include "program_options.hpp"
#include "puma560/model/model.hpp"
#include "report.hpp"
#include "singularity_map.hpp"

namespace fs = std::filesystem;

namespace {

using puma::analysis::InputError;

struct Options {
  puma::singularity_map::MapOptions map;
  fs::path out = "reports/singularity_map";
  std::string model_file;
};

const char* kHelp =
    "usage: singularity_map [--out DIR] [--samples N] [--seed S] [--threads T] [--grid N]\n"
    "                       [--tolerance RAD] [--model FILE]\n"
    "\n"
    "Singular loci of the PUMA 560 in joint space (det J = a2 (d4 c3 - a3 s3)\n"
    "(d4 s23 + a2 c2 + a3 c23) s5): checks the closed form against the numeric determinant\n"
    "at N random states; builds the CGAL arrangement of the shoulder and elbow curves in the\n"
    "(theta2, theta3) joint-limit box (polylines within RAD of the curves, default 1e-7, and\n"
    "a refinement study), counts its faces (the aspects), their areas and IK branch labels,\n"
    "and cross-checks them by a flood fill of the factors' signs on an N x N grid (default\n"
    "1000, 8 to 4000); checks that no pose has two IK solutions in one aspect (N random poses); "
    "exports\n"
    "the Cartesian images (shoulder cylinder, elbow spheres).\n"
    "Writes into DIR (default reports/singularity_map): singularity_map.json (format\n"
    "puma560-singularity-map/1), curves.csv, aspect_map.svg, cartesian_section.svg and\n"
    "*.off meshes. --samples N (default 100000), --seed S (default 1), --threads T (default\n"
    "2; the results do not depend on T). --model FILE replaces the embedded model data.\n"
    "Prints a summary on stdout and progress on stderr.\n"
    "Exit status: 0 when it ran (even when a check fails), 2 on bad usage or input, 3 on an\n"
    "internal error.\n";

Options parse_options(int argc, char** argv) {
  using puma::analysis::parse_integer_in;
  Options o;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--out") {
          o.out = value();
        } else if (a == "--samples") {
          o.map.samples = static_cast<int>(parse_integer_in(a, value(), 1, 100000000));
        } else if (a == "--seed") {
          o.map.seed = puma::analysis::parse_seed(value());
        } else if (a == "--threads") {
          o.map.threads = static_cast<int>(parse_integer_in(a, value(), 1, 256));
        } else if (a == "--grid") {
          // 4000^2 = 1.6e7 cells; 20000 took over 400 MB and minutes.
          o.map.grid = static_cast<int>(parse_integer_in(a, value(), 8, 4000));
        } else if (a == "--tolerance") {
          const std::string v = value();
          const std::optional<double> t = puma::analysis::parse_finite_number(v);
          if (!t || !(*t >= 1e-12 && *t < 0.1))
            throw InputError("--tolerance expects a number of radians in [1e-12, 0.1), got '" +
                             puma::printable(v) + "'");
          o.map.tolerance_rad = *t;
        } else if (a == "--model") {
          o.model_file = value();
        } else {
          return false;
        }
        return true;
      });
  return o;
}

int run(int argc, char** argv) {
  const Options o = parse_options(argc, argv);
  const puma::Model model = puma::analysis::load_model(o.model_file);
  puma::analysis::create_output_folder(o.out);
  puma::singularity_map::MapResults r;
  try {
    r = puma::singularity_map::run_singularity_map(model, o.map);
  } catch (const puma::ModelError& e) {
    throw InputError(e.what());  // the DH table does not have the PUMA 560 structure
  }
  const auto files = puma::singularity_map::write_outputs(r, o.out);
  std::cout << puma::singularity_map::summary_text(r);
  fmt::print(stderr, "singularity_map: wrote {} files into {}\n", files.size(), o.out.string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("singularity_map", [&] {
    try {
      return run(argc, argv);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());  // bad settings refused by the analysis: bad input
    }
  });
}
