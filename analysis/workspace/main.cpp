// workspace: the reachable workspace of the PUMA 560 under its joint limits (issue 6).
// A thin main over workspace.hpp: declares the options, runs the analysis, writes into --out
//   workspace.json (format puma560-workspace/1), convergence.csv,
//   wrist_centre_{alpha,hull}.{off,ply}, tool_{alpha,hull}.{off,ply},
//   wrist_centre_free_arm_alpha.off, section_<name>.svg, sigma_min_arm_plane.{svg,png},
//   dexterity_arm_plane.{svg,png}, dexterity_margin_arm_plane.{svg,png}, convergence.svg,
// prints the summary on stdout and progress on stderr. The files do not depend on --threads.
// Exit status: 0 when it ran, 2 on bad usage or bad input, 3 on an internal error.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "output.hpp"
#include "plots.hpp"
#include "program_options.hpp"
#include "puma560/model/model.hpp"
#include "report.hpp"
#include "workspace.hpp"

namespace fs = std::filesystem;

namespace {

using puma::analysis::InputError;
using puma::analysis::write_file;

const char* kDescription =
    "Samples the reachable wrist-centre and tool positions of the PUMA 560 under its joint\n"
    "limits and reports: alpha-shape and convex-hull volumes (CGAL) at N, 4N, ..., N 4^(L-1)\n"
    "samples (N --samples, L --levels; N 4^(L-1) at most 1e7) with their relative change;\n"
    "areas of the arm-plane section (theta1 = 0) with joints 2, 3 free (against the analytic\n"
    "annulus) and under the limits, and of horizontal sections z0 = Z (--heights) against\n"
    "quadrature references; the dexterous fraction (all of K random orientations reachable, K\n"
    "--orientations, at M sampled positions, M --dexterity-positions; K M at most 1e8) and\n"
    "sigma_min of the Jacobian, with maps on the arm plane (cells of --map-cell).\n"
    "Writes workspace.json (format puma560-workspace/1), convergence.csv, OFF/PLY meshes and\n"
    "SVG/PNG plots into the output folder; the files do not depend on --threads and are\n"
    "deterministic for a given --seed.\n";

struct Cli {
  puma::workspace::Options options;
  fs::path out = "reports/workspace";
  std::string model_file;
};

// The ranges are puma::workspace::validate's, which checks the products of counts after.
Cli parse(int argc, char** argv) {
  namespace pa = puma::analysis;
  Cli c;
  puma::workspace::Options& o = c.options;
  pa::ProgramApp app("workspace", kDescription, {});
  pa::add_samples_option(app, o.samples, 100, 100'000'000, "samples of the first level, N");
  pa::add_integer_option(app, "--levels", o.levels, 1, 8, "L", "levels of the convergence study");
  pa::add_seed_option(app, o.seed);
  pa::add_threads_option(app, o.threads, 256);
  pa::add_out_option(app, c.out);
  pa::add_number_option(app, "--tool", o.tool_length_m,
                        {.lo = 0, .hi = 1, .what = "a length", .unit = "m"}, "L6",
                        "the tool of the tool positions and the dexterity test");
  pa::add_number_option(app, "--alpha3", o.alpha_3d_m,
                        {.lo = 0, .hi = 1, .lo_open = true, .unit = "m"}, "R",
                        "the alpha radius of the 3-D shapes");
  pa::add_number_option(app, "--alpha2", o.alpha_2d_m,
                        {.lo = 0, .hi = 1, .lo_open = true, .unit = "m"}, "R",
                        "the alpha radius of the sections");
  pa::add_number_list_option(app, "--heights", o.heights_m, 100, {.lo = -2, .hi = 2, .unit = "m"},
                             "Z1,Z2,...", "the heights z0 of the horizontal sections");
  pa::add_integer_option(app, "--orientations", o.orientations, 1, 100000, "K",
                         "random orientations of the dexterity test");
  pa::add_integer_option(app, "--dexterity-positions", o.dexterity_positions, 1, 10'000'000, "M",
                         "sampled positions of the dexterity test");
  pa::add_number_option(app, "--map-cell", o.map_cell_m, {.lo = 0.002, .hi = 0.5, .unit = "m"}, "C",
                        "the cell of the arm-plane maps");
  pa::add_integer_option(app, "--reference-intervals", o.reference_intervals, 16, 10'000'000, "I",
                         "intervals of the reference quadratures");
  app.add_flag_callback(
      "--no-meshes", [&o] { o.meshes = false; }, "writes no OFF/PLY mesh");
  pa::add_model_option(app, c.model_file);
  pa::parse(app, argc, argv);
  try {
    puma::workspace::validate(o);
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  return c;
}

// One line per stage, and a percentage on long ones (at most every 10 %).
class ProgressPrinter {
 public:
  void operator()(const std::string& stage, std::size_t done, std::size_t total) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const int percent = total ? static_cast<int>(100 * done / total) : 100;
    if (stage != stage_) {
      stage_ = stage;
      last_ = -100;
      fmt::print(stderr, "workspace: {} ({:.1f} s)\n", stage, elapsed());
    }
    if (total > 1 && percent >= last_ + 10) {
      last_ = percent;
      fmt::print(stderr, "  {:>3} %\n", percent);
    }
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::mutex mutex_;
  std::string stage_;
  int last_ = -100;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

int run(int argc, char** argv) {
  const Cli cli = parse(argc, argv);
  const puma::Model model = puma::analysis::load_model(cli.model_file);
  puma::KinematicParameters p;
  try {
    p = puma::kinematic_parameters(model, cli.options.tool_length_m);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  puma::analysis::create_output_folder(cli.out);

  ProgressPrinter printer;
  const puma::workspace::Result r = puma::workspace::run_workspace(
      p, cli.options,
      [&](const std::string& s, std::size_t d, std::size_t t) { printer(s, d, t); });

  using namespace puma::workspace;
  std::vector<std::string> files = {"convergence.csv", "convergence.svg"};
  write_file(cli.out / "convergence.csv", convergence_csv(r));
  write_file(cli.out / "convergence.svg", convergence_svg(r));
  if (cli.options.meshes) {
    for (const Solid& s : r.solids) {
      const bool both = s.study.name != "wrist_centre_free_arm";
      write_file(cli.out / (s.study.name + "_alpha.off"), mesh_off(s.finest.boundary));
      files.push_back(s.study.name + "_alpha.off");
      if (!both) continue;
      write_file(cli.out / (s.study.name + "_alpha.ply"), mesh_ply(s.finest.boundary));
      write_file(cli.out / (s.study.name + "_hull.off"), mesh_off(s.finest.hull));
      write_file(cli.out / (s.study.name + "_hull.ply"), mesh_ply(s.finest.hull));
      files.insert(files.end(), {s.study.name + "_alpha.ply", s.study.name + "_hull.off",
                                 s.study.name + "_hull.ply"});
    }
  }
  for (const Section& s : r.sections) {
    write_file(cli.out / ("section_" + s.study.name + ".svg"), section_svg(s));
    files.push_back("section_" + s.study.name + ".svg");
  }
  auto write_map = [&](const Map& m, const std::string& stem, const std::string& title,
                       const std::string& label, double lo, double hi) {
    write_file(cli.out / (stem + ".svg"), map_svg(m, title, label, lo, hi));
    const std::vector<std::uint8_t> png = map_png(m, lo, hi, 4);
    write_file(cli.out / (stem + ".png"), std::string(png.begin(), png.end()));
    files.insert(files.end(), {stem + ".svg", stem + ".png"});
  };
  double sigma_hi = 0;
  for (const double v : r.singularity.map.value)
    if (v > sigma_hi) sigma_hi = v;
  write_map(r.singularity.map, "sigma_min_arm_plane",
            "sigma_min(J_0W), best configuration, theta5 = pi/2", "sigma_min", 0,
            sigma_hi > 0 ? sigma_hi : 1);
  write_map(r.dexterity.map, "dexterity_arm_plane",
            "fraction of " + std::to_string(r.dexterity.orientations) +
                " orientations reachable (tool point)",
            "fraction", 0, 1);
  if (r.dexterity.exact_fraction_wrist) {
    double lo = 0, hi = 0;
    for (const double v : r.dexterity.margin_map.value)
      if (!std::isnan(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    write_map(r.dexterity.margin_map, "dexterity_margin_arm_plane",
              "exact dexterity margin of the wrist centre (>= 0: dexterous)", "margin", lo,
              hi > lo ? hi : lo + 1);
  }
  write_file(cli.out / "workspace.json", result_json(r, p, files));
  std::cout << summary_text(r);
  fmt::print(stderr, "workspace: done in {:.1f} s ({} threads); wrote {} and {} other files\n",
             printer.elapsed(), cli.options.threads, (cli.out / "workspace.json").string(),
             files.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("workspace", [&] { return run(argc, argv); });
}
