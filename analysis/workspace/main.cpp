// workspace: the reachable workspace of the PUMA 560 under its joint limits (issue 6).
// A thin main over workspace.hpp: parses options, runs the analysis, writes into --out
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

const char* kHelp =
    "usage: workspace [--samples N] [--levels L] [--seed S] [--threads T] [--out DIR]\n"
    "                 [--tool L6] [--alpha3 R] [--alpha2 R] [--heights Z1,Z2,...]\n"
    "                 [--orientations K] [--dexterity-positions M] [--map-cell C]\n"
    "                 [--reference-intervals I] [--no-meshes] [--model FILE]\n"
    "\n"
    "Samples the reachable wrist-centre and tool positions of the PUMA 560 under its joint\n"
    "limits and reports: alpha-shape and convex-hull volumes (CGAL) at N, 4N, ..., N 4^(L-1)\n"
    "samples with their relative change (default N 10000, L 3; N 4^(L-1) at most 1e7);\n"
    "areas of the arm-plane section (theta1 = 0) with joints 2, 3 free (against the analytic\n"
    "annulus) and under the limits, and of horizontal sections z0 = Z (default -0.4,0,0.4 m,\n"
    "at most 100 heights) against quadrature references;\n"
    "the dexterous fraction (all of K random orientations reachable, default K 64, at M\n"
    "sampled positions, default 2000; K M at most 1e8) and sigma_min of the Jacobian, with\n"
    "maps on the arm plane (cells of C m, default 0.02). --tool L6 (default 0.1 m) sets the tool "
    "of the tool\n"
    "positions and the dexterity test; --alpha3 / --alpha2 the alpha radii (defaults 0.1 and\n"
    "0.05 m). Writes workspace.json (format puma560-workspace/1), convergence.csv, OFF/PLY\n"
    "meshes and SVG/PNG plots into DIR (default reports/workspace); the files do not depend on\n"
    "--threads (default 2). Deterministic for a given --seed (default 1).\n"
    "Exit status: 0 when it ran, 2 on bad usage or bad input, 3 on an internal error.\n";

template <class T>
T parse_number(const std::string& option, const std::string& v) {
  std::istringstream in(v);
  T x{};
  in >> x;
  if (v.empty() || !in || !in.eof() || (std::is_unsigned_v<T> && v.find('-') != std::string::npos))
    throw InputError(option + " expects a number, got '" + puma::printable(v) + "'");
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(x))
      throw InputError(option + " expects a finite number, got '" + puma::printable(v) + "'");
  return x;
}

struct Cli {
  puma::workspace::Options options;
  fs::path out = "reports/workspace";
  std::string model_file;
};

Cli parse(int argc, char** argv) {
  Cli c;
  puma::workspace::Options& o = c.options;
  puma::analysis::parse_arguments(
      argc, argv, kHelp, [&](const std::string& a, const puma::analysis::OptionValue& value) {
        if (a == "--samples") {
          o.samples = parse_number<std::size_t>(a, value());
        } else if (a == "--levels") {
          o.levels = parse_number<int>(a, value());
        } else if (a == "--seed") {
          o.seed = parse_number<std::uint64_t>(a, value());
        } else if (a == "--threads") {
          o.threads = parse_number<int>(a, value());
        } else if (a == "--out") {
          c.out = value();
        } else if (a == "--tool") {
          o.tool_length_m = parse_number<double>(a, value());
        } else if (a == "--alpha3") {
          o.alpha_3d_m = parse_number<double>(a, value());
        } else if (a == "--alpha2") {
          o.alpha_2d_m = parse_number<double>(a, value());
        } else if (a == "--heights") {
          o.heights_m.clear();
          for (const std::string& item : puma::analysis::parse_list(a, value(), 100))
            o.heights_m.push_back(parse_number<double>(a, item));
        } else if (a == "--orientations") {
          o.orientations = parse_number<int>(a, value());
        } else if (a == "--dexterity-positions") {
          o.dexterity_positions = parse_number<std::size_t>(a, value());
        } else if (a == "--map-cell") {
          o.map_cell_m = parse_number<double>(a, value());
        } else if (a == "--reference-intervals") {
          o.reference_intervals = parse_number<int>(a, value());
        } else if (a == "--no-meshes") {
          o.meshes = false;
        } else if (a == "--model") {
          c.model_file = value();
        } else {
          return false;
        }
        return true;
      });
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
