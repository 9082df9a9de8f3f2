// puma check-dh: the guard users run in their own CI. Compares a model data file (default:
// the embedded one) against the published reference (lib/puma560/model_check/reference_values.cpp,
// or --reference FILE) and prints every difference as a diff line; see
// lib/puma560/model_check/check_dh.hpp for the four groups of checks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "check_dh_report.hpp"
#include "command.hpp"
#include "common_options.hpp"
#include "json_output.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/model/model.hpp"
#include "puma560/model_check/check_dh.hpp"
#include "puma560/output/atomic_file.hpp"
#include "puma560/output/in_progress_marker.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/output/printable.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma check-dh --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "guard: a model data file against the published DH table and parameters",
    .description =
        R"(Checks a model data file (default: the embedded lib/puma560/model/puma560_akb.json)
the way a CI guard would, and prints every difference:
  data_file         the file parses and passes the loader's validation
  values            every numeric entry (DH table, joint and torque limits, masses,
                    centres of mass, inertias, motor inertias, gear ratios,
                    friction, gravity, tool length) equals the reference
                    (relative 1e-12)
  named_poses       FK of the file's table at qz, qr, qstretch (DH product and
                    closed form, l6 = 0 and 0.1 m) equals the values derived by
                    hand from the reference table (1e-12 m)
  singular_factors  the stored closed form det J = a2 (d4 c3 - a3 s3)(d4 s23 +
                    a2 c2 + a3 c23) s5 equals the file's numeric det J at 200
                    states, the file's Jacobian is singular on the elbow, shoulder
                    and wrist loci of the reference table, and the elbow angle
                    atan2(d4, a3) and shoulder radius |d2 + d3| match (1e-12)
The reference is thesis Table 1.1 with the Armstrong-Khatib-Burdick 1986 parameters
as tabulated by Corke, typed by hand in lib/puma560/model_check/reference_values.cpp, or
--reference FILE (another valid data file, e.g. your calibrated model).)",
    .notes = {R"(Exit status: 0 when every group passes, 1 when any differs (an invalid --model
file is a failed data_file group, with the loader's message), 2 on bad usage, an
unreadable or non-JSON file, a key given twice in an object, a path that is not a
regular file or a file larger than 16 MiB, or an invalid --reference file.)"},
};

// The file of --model or --reference: a regular file of at most 16 MiB (ModelError: exit 2).
std::string read_text(const std::string& path) {
  return io::read_data_file<ModelError>(path, io::kMaxDataFileBytes, "model data file");
}

std::string number(double x) { return std::isnan(x) ? "-" : significant(x, 10); }

}  // namespace

Json check_dh_json(const DhCheckReport& r) {
  Json j = {{"format", "puma560-check-dh/1"},
            {"file", r.file},
            {"reference", r.reference},
            {"pass", r.pass()}};
  Json groups = Json::array();
  for (const DhCheckGroup& g : r.groups) {
    Json d = Json::array();
    for (const DhCheckDifference& x : g.differences) {
      Json e = {{"key", x.key}, {"reference", x.reference}, {"actual", x.actual}};
      if (!x.note.empty()) e["note"] = x.note;
      d.push_back(e);
    }
    groups.push_back({{"name", g.name},
                      {"description", g.description},
                      {"ran", g.ran},
                      {"pass", g.ran && g.pass},
                      {"compared", g.compared},
                      {"worst_deviation", g.worst_deviation},
                      {"tolerance", g.tolerance},
                      {"summary", g.summary},
                      {"differences", d}});
  }
  j["groups"] = groups;
  return j;
}

namespace {

// The one-screen diff: a line per group, then each difference indented under it.
std::string report_text(const DhCheckReport& r) {
  std::ostringstream s;
  s << "check-dh: " << printable(r.file) << "\n  against " << printable(r.reference) << "\n\n";
  int failed = 0;
  for (const DhCheckGroup& g : r.groups) {
    const bool ok = g.ran && g.pass;
    failed += ok ? 0 : 1;
    std::string name = g.name;
    name.resize(18, ' ');
    s << "  " << name << (ok ? "pass  " : g.ran ? "FAIL  " : "----  ") << g.summary << "\n";
    for (const DhCheckDifference& d : g.differences) {
      // Keys and notes can quote the file (a key it has, the loader's message with its path).
      s << "      " << printable(d.key) << ": ";
      if (!d.note.empty())
        s << printable_message(d.note)
          << (std::isnan(d.actual) && d.key != "validation"
                  ? " (reference " + number(d.reference) + ")"
                  : "");
      else
        s << "reference " << number(d.reference) << ", file " << number(d.actual) << " (diff "
          << (d.actual - d.reference >= 0 ? "+" : "") << number(d.actual - d.reference) << ")";
      s << "\n";
    }
  }
  s << "\n"
    << (failed == 0 ? "check-dh: PASS (every group)"
                    : "check-dh: FAIL (" + std::to_string(failed) + " of " +
                          std::to_string(r.groups.size()) + " groups did not pass)")
    << "\n";
  return s.str();
}

}  // namespace

std::string check_dh_markdown(const DhCheckReport& r) {
  std::ostringstream s;
  s << "# check-dh\n\nFile `" << r.file << "` against " << r.reference << ".\n\n"
    << "| group | result | compared | worst deviation | tolerance | summary |\n"
    << "|---|---|---|---|---|---|\n";
  for (const DhCheckGroup& g : r.groups)
    s << "| " << g.name << " | " << (g.ran ? (g.pass ? "pass" : "**FAIL**") : "not run") << " | "
      << g.compared << " | " << number(g.worst_deviation) << " | " << number(g.tolerance) << " | "
      << g.summary << " |\n";
  for (const DhCheckGroup& g : r.groups) {
    if (g.differences.empty()) continue;
    s << "\n## " << g.name << ": differences\n\n| quantity | reference | file |\n|---|---|---|\n";
    for (const DhCheckDifference& d : g.differences)
      s << "| " << d.key << " | " << number(d.reference) << " | "
        << (d.note.empty() ? number(d.actual) : d.note) << " |\n";
  }
  return s.str();
}

namespace {

struct CheckDhSettings {
  std::optional<std::string> model_file;
  std::optional<std::string> reference_file;
  bool json = false;
  std::optional<std::string> out;
};

void declare_check_dh_options(CommandOptions& o, CheckDhSettings& s) {
  add_model_option(o, s.model_file);
  add_text_option(o, "--reference", "FILE",
                  "compare against FILE (a valid model data file, at most 16 MiB)\n"
                  "instead of the built-in reference",
                  s.reference_file);
  add_json_option(o, s.json);
  add_out_option(o, "also write DIR/check_dh.json and DIR/check_dh.md (DIR is created)", s.out);
}

int run_check_dh(const CheckDhSettings& s) {
  std::string file_text, file_origin;
  if (const std::optional<std::string>& m = s.model_file) {
    file_text = read_text(*m);
    file_origin = *m;
  } else {
    file_text = std::string(embedded_model_json());
    file_origin = "<embedded lib/puma560/model/puma560_akb.json>";
  }
  DataEntries reference = reference_entries();
  std::string reference_origin = reference_description();
  if (const std::optional<std::string>& ref = s.reference_file) {
    const std::string text = read_text(*ref);
    parse_model(text, *ref);  // a reference must itself be a valid data file (ModelError: 2)
    reference = data_entries(text, *ref);
    reference_origin = "reference file " + *ref;
  }
  const DhCheckReport report = check_dh(file_text, file_origin, reference, reference_origin);
  const Json j = check_dh_json(report);
  if (const std::optional<std::string>& out = s.out) {
    create_out_directory(*out);
    begin_output_run(*out, "puma check-dh", {"check_dh.json", "check_dh.md"});
    write_file_atomically(std::filesystem::path(*out) / "check_dh.json", dump_json(j));
    write_file_atomically(std::filesystem::path(*out) / "check_dh.md", check_dh_markdown(report));
    finish_output_run(*out);
  }
  std::cout << (s.json ? dump_json(j) : report_text(report));
  return report.pass() ? 0 : 1;
}

}  // namespace

Command check_dh_command() {
  return make_command("check-dh", kHelp, declare_check_dh_options, run_check_dh);
}

}  // namespace puma::cli
