// singularity_map: the singular loci of the PUMA 560 (issue 6). Checks the closed form of
// det J, builds the arrangement of the singular curves in the (theta2, theta3) joint-limit
// box with CGAL, counts and labels the aspects, cross-checks them on a grid, checks
// non-cuspidality, and exports the Cartesian images. Everything is in singularity_map.hpp;
// this file declares the options and writes the files (report.hpp).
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
namespace pa = puma::analysis;

namespace {

using puma::analysis::InputError;

struct Options {
  puma::singularity_map::MapOptions map;
  fs::path out = "reports/singularity_map";
  std::string model_file;
};

const char* kDescription =
    "Singular loci of the PUMA 560 in joint space (det J = a2 (d4 c3 - a3 s3)\n"
    "(d4 s23 + a2 c2 + a3 c23) s5): checks the closed form against the numeric determinant\n"
    "at random states; builds the CGAL arrangement of the shoulder and elbow curves in the\n"
    "(theta2, theta3) joint-limit box (polylines within --tolerance of the curves, and a\n"
    "refinement study), counts its faces (the aspects), their areas and IK branch labels, and\n"
    "cross-checks them by a flood fill of the factors' signs on a grid; checks that no pose\n"
    "has two IK solutions in one aspect (random poses); exports the Cartesian images\n"
    "(shoulder cylinder, elbow spheres).\n"
    "Writes into the output folder: singularity_map.json (format puma560-singularity-map/1),\n"
    "curves.csv, aspect_map.svg, cartesian_section.svg and *.off meshes.\n";

// The options, in --help order.
void declare_options(CLI::App& app, Options& o) {
  pa::add_out_option(app, o.out);
  pa::add_samples_option(app, o.map.samples, 1, 100'000'000,
                         "random states of the det J check and random poses of the "
                         "non-cuspidality check");
  pa::add_seed_option(app, o.map.seed);
  pa::add_threads_option(app, o.map.threads, 256);
  // 4000^2 = 1.6e7 cells; 20000 took over 400 MB and minutes.
  pa::add_integer_option(app, "--grid", o.map.grid, 8, 4000, "N",
                         "cells a side of the flood-fill grid that cross-checks the aspects");
  pa::add_number_option(app, "--tolerance", o.map.tolerance_rad,
                        {.lo = 1e-12, .hi = 0.1, .hi_open = true, .what = "a number of radians"},
                        "RAD", "how far the arrangement's polylines may lie from the curves");
  pa::add_model_option(app, o.model_file);
}

int run(int argc, char** argv) {
  const Options o = pa::parse_program<Options>(
      argc, argv, "singularity_map", kDescription,
      {.prints = "Prints a summary on stdout and progress on stderr.",
       .exit_statuses = {.ran = "(even when a check fails)", .bad_input = "input"}},
      declare_options);
  const puma::Model model = puma::analysis::load_model(o.model_file);
  puma::analysis::create_output_folder(o.out);
  const puma::singularity_map::MapResults r =
      puma::singularity_map::run_singularity_map(model, o.map);
  const auto files = puma::singularity_map::write_outputs(r, o.out);
  std::cout << puma::singularity_map::summary_text(r);
  fmt::print(stderr, "singularity_map: wrote {} files into {}\n", files.size(), o.out.string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main_refusing_settings("singularity_map",
                                                    [&] { return run(argc, argv); });
}
