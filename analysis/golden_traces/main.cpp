// golden_traces: the golden reference sets of tests/golden/traces (the ten thesis
// experiments, downsampled, and the IK and dynamics reference sets) — recording them,
// assembling them with tolerances derived from measured spread, and comparing fresh runs.
//   golden_traces record   --out DIR [--step-scale S] [--only NAME] [--threads T]
//   golden_traces assemble --reference DIR --variant DIR LABEL [--variant DIR LABEL ...]
//                          --reason TEXT --date DATE --out DIR
//   golden_traces compare  [--golden DIR] [--only NAME] [--out DIR] [--threads T]
// tools/regen-golden drives record and assemble; the test suite and the main job run compare.
// Exit status: record/assemble 0 when done; compare 0 when every set is within tolerance,
// 1 when any is not; 2 bad usage or input; 3 internal error.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "golden_compare.hpp"
#include "golden_runs.hpp"
#include "golden_tolerance.hpp"
#include "markdown_table.hpp"
#include "output.hpp"
#include "parallel.hpp"
#include "path_component.hpp"
#include "program_options.hpp"
#include "puma560/io/data_file.hpp"
#include "puma560/model/data_directory.hpp"
#include "puma560/model/model.hpp"
#include "puma560/output/number_format.hpp"
#include "puma560/scenario/scenario.hpp"

#ifndef PUMA_CXX_FLAGS
#define PUMA_CXX_FLAGS "unknown"
#endif

namespace fs = std::filesystem;
using puma::analysis::InputError;
namespace golden = puma::golden;

namespace {

const char* kDescription =
    "Golden reference sets: the ten thesis experiments of the scenario folder (every 50 ms: q,\n"
    "qd, tau, tool position, compliance-frame errors, measured force, force integral, V; with\n"
    "the run's status and end time), the IK reference set (64 FK poses and their eight IK\n"
    "solutions) and the dynamics reference set (64 states: RNE torque, gravity torque, A(q)).\n"
    "The options below go before or after the mode; `golden_traces MODE --help` lists the\n"
    "mode's own.\n";

// The modes' descriptions are word-wrapped in --help.
const char* kRecord = "runs every set (or one) and writes DIR/<name>.csv at full precision";
const char* kAssemble =
    "writes the golden folder: the reference CSVs with a provenance header (commit, compiler, "
    "flags, integrator, step, date, reason) and manifest.json with the per-signal, per-second "
    "tolerances max(10 x spread, 1e-12 x scale), the spread being the largest |variant - "
    "reference| over the variants";
const char* kCompare =
    "runs every set (or one) and compares it with the golden folder; prints the largest "
    "deviation per set and, with an output folder, writes golden_traces.json and "
    "golden_traces.md (largest deviation per signal) into it";

const char* kFooter =
    "Exit status: compare 0 when every set is within tolerance, 1 otherwise; 2 on bad usage or\n"
    "bad input; 3 on an internal error.\n";

struct Options {
  fs::path out, golden = puma::data_directory() / "tests/golden/traces", reference,
                scenarios = puma::data_directory() / "scenarios";
  std::vector<std::pair<fs::path, std::string>> variants;
  std::string only, reason, date;
  double step_scale = 1;
  int threads = 2;
  bool quiet = false;
};

// A golden CSV or the manifest: a regular file of at most 16 MiB (else InputError naming it).
std::string read_file(const fs::path& p, std::string_view what) {
  return puma::io::read_data_file<InputError>(p.string(), puma::io::kMaxDataFileBytes, what);
}

// Each set is written as OUT/<name>.csv: a scenario file's name must be a portable file name
// and not that of another set, ignoring case (a scenarios/ik_reference.json once made record
// run ik_reference twice and write one CSV for two sets).
// A text written into a header line of every CSV (# reason:, # date:, # tolerances:): a line
// break or another control character in it would forge a header line ("# status: diverged")
// that compare then refuses.
CLI::Validator header_text() {
  return {[](std::string& v) -> std::string {
            for (const char c : v)
              if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
                return ": a control character in '" + puma::printable(v) +
                       "' (it is written into a header line of every CSV)";
            return "";
          },
          ""};
}

// A required option of assemble whose text goes into a header line of every CSV (--reason,
// --date).
void add_header_option(CLI::App& mode, const std::string& name, const std::string& placeholder,
                       const std::string& help, std::string& value) {
  puma::analysis::add_value_option(
      mode, {.name = name, .placeholder = placeholder, .help = help, .check = header_text()},
      [&value](const std::string& v) { value = v; })
      ->required();
}

void check_set_names(const std::vector<std::string>& all, const Options& o) {
  const std::size_t scenarios = all.size() - 2;  // then ik_reference, dynamics_reference
  for (std::size_t i = 0; i < scenarios; ++i) {
    const std::string file = puma::printable((o.scenarios / (all[i] + ".json")).string());
    if (!puma::analysis::is_plain_path_component(all[i] + ".csv"))
      throw InputError(file +
                       ": its name is not a portable file name (A-Za-z0-9._-), and each set is "
                       "written as <name>.csv");
    for (std::size_t j = 0; j < all.size(); ++j)
      if (j != i && (j < i || j >= scenarios) &&
          puma::analysis::same_file_name_ignoring_case(all[i], all[j]))
        throw InputError(file + ": its set name is that of " +
                         (j >= scenarios
                              ? "the built-in set '" + all[j] + "'"
                              : "the scenario file " + puma::printable(all[j]) + ".json") +
                         " (ignoring case): one CSV for two sets");
  }
}

std::vector<std::string> selected(const Options& o) {
  std::vector<std::string> all = golden::set_names(o.scenarios.string());
  check_set_names(all, o);
  if (o.only.empty()) return all;
  for (const std::string& n : all)
    if (n == o.only) return {n};
  throw InputError("--only: no golden set '" + puma::printable(o.only) + "'");
}

// Runs `names` on `threads` threads; results in the order of `names` (deterministic). A bad
// scenario file (its loader's ScenarioError or ModelError, an unreachable task) is bad input,
// exit 2 naming it; anything else is an internal error.
std::vector<golden::GoldenSet> run_sets(const std::vector<std::string>& names, const Options& o) {
  std::vector<golden::GoldenSet> sets(names.size());
  std::vector<std::exception_ptr> errors(names.size());
  std::mutex m;  // the progress lines
  std::size_t done = 0;
  puma::analysis::parallel_for(
      names.size(), o.threads,
      [&](std::size_t i) {
        try {
          sets[i] = golden::make_set(names[i], o.scenarios.string(), o.step_scale);
        } catch (...) {
          errors[i] = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(m);
        ++done;
        if (!o.quiet)
          std::cerr << "golden_traces: [" << done << "/" << names.size() << "] "
                    << puma::printable(names[i]) << "\n";
      },
      1);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!errors[i]) continue;
    const std::string set = puma::printable(names[i]);
    try {
      std::rethrow_exception(errors[i]);
    } catch (const puma::ScenarioError& e) {
      throw InputError(set + ": " + e.what());
    } catch (const puma::ModelError& e) {
      throw InputError(set + ": " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(set + ": " + e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error(set + ": " + e.what());
    }
  }
  return sets;
}

std::string compiler() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

int record(const Options& o) {
  puma::analysis::create_output_folder(o.out);
  const std::vector<std::string> names = selected(o);
  for (golden::GoldenSet& s : run_sets(names, o)) {
    s.provenance.insert(
        s.provenance.begin(),
        {{"commit", puma::build_commit()}, {"compiler", compiler()}, {"flags", PUMA_CXX_FLAGS}});
    puma::analysis::write_file(o.out / (s.name + ".csv"), golden::to_csv(s));
  }
  std::cout << "recorded " << names.size() << " sets in " << o.out.string() << "\n";
  return 0;
}

golden::GoldenSet load_set(const fs::path& dir, const std::string& name) {
  const fs::path p = dir / (name + ".csv");
  try {
    return golden::parse_csv(read_file(p, "golden set"), name, p.string());
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

std::string provenance_value(const golden::GoldenSet& s, const std::string& key) {
  for (const auto& [k, v] : s.provenance)
    if (k == key) return v;
  return "";
}

int assemble(const Options& o) {
  puma::analysis::create_output_folder(o.out);
  golden::Manifest m;
  m.rule.window_s = golden::kToleranceWindow_s;
  for (const auto& [dir, label] : o.variants) m.variants.push_back(label);
  const std::vector<std::string> names = golden::set_names(o.scenarios.string());
  for (const std::string& name : names) {
    golden::GoldenSet ref = load_set(o.reference, name);
    std::vector<golden::GoldenSet> vars;
    for (const auto& [dir, label] : o.variants) vars.push_back(load_set(dir, name));
    m.sets.push_back(golden::derive_tolerances(ref, vars, m.rule));
    if (!m.sets.back().status_agrees)
      std::cerr << "golden_traces: warning: " << name << ": a variant ended with another status\n";
    if (m.generated.empty())
      m.generated = {{"commit", provenance_value(ref, "commit")},
                     {"compiler", provenance_value(ref, "compiler")},
                     {"flags", provenance_value(ref, "flags")},
                     {"date", o.date},
                     {"reason", o.reason}};
    ref.provenance.emplace_back("date", o.date);
    ref.provenance.emplace_back("reason", o.reason);
    ref.provenance.emplace_back("tolerances", "manifest.json (derived from: " + m.variants.front() +
                                                  (m.variants.size() > 1 ? ", ..." : "") + ")");
    puma::analysis::write_file(o.out / (name + ".csv"), golden::to_csv(ref));
  }
  puma::analysis::write_file(o.out / "manifest.json", golden::manifest_json(m));
  std::cout << "assembled " << names.size() << " golden sets in " << o.out.string() << "\n";
  return 0;
}

nlohmann::ordered_json comparison_json(const std::vector<golden::SetComparison>& cs,
                                       const golden::Manifest& m) {
  nlohmann::ordered_json j;
  j["format"] = "puma560-golden-comparison/1";
  j["golden_generated"] = m.generated;
  bool pass = true;
  nlohmann::ordered_json sets = nlohmann::ordered_json::array();
  for (const golden::SetComparison& c : cs) {
    pass = pass && c.pass;
    nlohmann::ordered_json sig = nlohmann::ordered_json::array();
    for (const golden::SignalDeviation& d : c.signals)
      sig.push_back({{"signal", d.signal},
                     {"max_abs_deviation", d.max_abs_deviation},
                     {"worst_ratio", d.worst_ratio},
                     {"tolerance_at_worst", d.tolerance},
                     {"at", d.at}});
    sets.push_back({{"name", c.name},
                    {"pass", c.pass},
                    {"golden_status", c.golden_status},
                    {"fresh_status", c.fresh_status},
                    {"end_time_deviation_s", c.end_time_deviation_s},
                    {"end_time_tolerance_s", c.end_time_tolerance_s},
                    {"golden_rows", c.golden_rows},
                    {"fresh_rows", c.fresh_rows},
                    {"problems", c.problems},
                    {"signals", sig}});
  }
  j["pass"] = pass;
  j["sets"] = sets;
  return j;
}

// A provenance entry of the manifest ("unknown" when it does not record it).
std::string generated(const golden::Manifest& m, const std::string& key) {
  const auto it = m.generated.find(key);
  return it == m.generated.end() ? "unknown" : it->second;
}

std::string comparison_markdown(const std::vector<golden::SetComparison>& cs,
                                const golden::Manifest& m) {
  std::ostringstream s;
  s << "# Golden comparisons\n\nGolden sets of tests/golden/traces, generated at commit `"
    << generated(m, "commit") << "` (" << generated(m, "compiler") << ", " << generated(m, "date")
    << "; reason: " << generated(m, "reason") << "). Tolerances: max("
    << puma::significant(m.rule.safety, 3) << " × spread, "
    << puma::significant(m.rule.relative_floor, 3) << " × scale) per signal and "
    << puma::significant(m.rule.window_s, 3) << " s window; spread from: ";
  for (std::size_t i = 0; i < m.variants.size(); ++i) s << (i ? "; " : "") << m.variants[i];
  puma::analysis::MarkdownTable sets(
      {"set", "result", "status", "rows", "worst signal", "max deviation", "ratio to tolerance"});
  for (const golden::SetComparison& c : cs) {
    const golden::SignalDeviation* worst = nullptr;
    for (const auto& d : c.signals)
      if (!worst || d.worst_ratio > worst->worst_ratio) worst = &d;
    sets.add_row({c.name, c.pass ? "pass" : "**FAIL**", c.fresh_status,
                  std::to_string(c.compared_rows), worst ? worst->signal : "-",
                  worst ? puma::significant(worst->max_abs_deviation, 3) : "-",
                  worst ? puma::significant(worst->worst_ratio, 3) : "-"});
  }
  s << ".\n\n" << sets.str();
  // Largest deviation per signal over all sets.
  std::map<std::string, golden::SignalDeviation> by_signal;
  std::map<std::string, std::string> where;
  for (const golden::SetComparison& c : cs)
    for (const auto& d : c.signals) {
      auto it = by_signal.find(d.signal);
      if (it == by_signal.end() || d.worst_ratio > it->second.worst_ratio) {
        by_signal[d.signal] = d;
        where[d.signal] = c.name;
      }
    }
  puma::analysis::MarkdownTable signals(
      {"signal", "set", "max deviation", "tolerance there", "ratio"});
  for (const auto& [sig, d] : by_signal)
    signals.add_row({sig, where[sig], puma::significant(d.max_abs_deviation, 3),
                     puma::significant(d.tolerance, 3), puma::significant(d.worst_ratio, 3)});
  s << "\n## Largest deviation per signal\n\n" << signals.str();
  for (const golden::SetComparison& c : cs)
    for (const std::string& p : c.problems) s << "\n- " << c.name << ": " << p;
  s << "\n";
  return s.str();
}

int compare(const Options& o) {
  const fs::path manifest_path = o.golden / "manifest.json";
  golden::Manifest m;
  try {
    m = golden::parse_manifest(read_file(manifest_path, "golden manifest"), manifest_path.string());
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
  if (!o.out.empty()) puma::analysis::create_output_folder(o.out);
  const std::vector<std::string> names = selected(o);
  // The golden files are read and checked against the manifest before any run.
  std::vector<golden::GoldenSet> goldens;
  std::vector<golden::SetTolerances> tolerances;
  for (const std::string& name : names) {
    goldens.push_back(load_set(o.golden, name));
    try {
      tolerances.push_back(golden::find_set(m, name));
      golden::check_tolerances_fit(tolerances.back(), goldens.back(), m.rule,
                                   manifest_path.string());
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }
  const std::vector<golden::GoldenSet> fresh = run_sets(names, o);
  std::vector<golden::SetComparison> cs;
  for (std::size_t i = 0; i < names.size(); ++i)
    cs.push_back(golden::compare_set(goldens[i], tolerances[i], m.rule, fresh[i]));
  bool pass = true;
  std::cout << "golden comparisons (" << o.golden.string() << ", generated at "
            << generated(m, "commit") << ")\n";
  for (const golden::SetComparison& c : cs) {
    pass = pass && c.pass;
    double worst = 0;
    std::string worst_sig = "-";
    for (const auto& d : c.signals)
      if (d.worst_ratio >= worst) {
        worst = d.worst_ratio;
        worst_sig = d.signal;
      }
    std::string name = c.name;
    name.resize(22, ' ');
    std::cout << "  " << name << (c.pass ? "pass  " : "FAIL  ") << c.fresh_status << ", "
              << (worst == 0 ? std::string("bit-identical to the golden file")
                             : "worst " + worst_sig + " at " + puma::significant(worst, 3) +
                                   " of its tolerance")
              << "\n";
    for (const std::string& p : c.problems) std::cout << "      " << p << "\n";
  }
  if (!o.out.empty()) {
    puma::analysis::write_file(o.out / "golden_traces.json", comparison_json(cs, m).dump(1) + "\n");
    puma::analysis::write_file(o.out / "golden_traces.md", comparison_markdown(cs, m));
  }
  std::cout << (pass ? "every golden set within tolerance\n" : "GOLDEN MISMATCH\n");
  return pass ? 0 : 1;
}

int run(int argc, char** argv) {
  namespace pa = puma::analysis;
  Options o;
  CLI::App app(kDescription, "golden_traces");
  pa::set_help(app, kFooter);
  app.require_subcommand(1);
  app.fallthrough();  // the options of every mode are accepted after the mode
  app.get_formatter()->label("SUBCOMMAND", "MODE");
  pa::add_scenarios_option(app, o.scenarios);
  pa::add_threads_option(app, o.threads, 64);
  pa::add_quiet_option(app, o.quiet, "no progress on stderr");

  CLI::App* record_mode = app.add_subcommand("record", kRecord);
  pa::set_help(*record_mode, kFooter);
  record_mode->group("Modes");
  pa::add_out_option(*record_mode, o.out)->required();
  // Below 0.01 a run is over 100 times the work of the recorded one (minutes each).
  pa::add_number_option(*record_mode, "--step-scale", o.step_scale, {.lo = 0.01, .hi = 1}, "S",
                        "the integration step of every scenario times S");
  pa::add_path_option(*record_mode, "--only", o.only, "NAME", "only the set NAME");

  CLI::App* assemble_mode = app.add_subcommand("assemble", kAssemble);
  pa::set_help(*assemble_mode, kFooter);
  assemble_mode->group("Modes");
  pa::add_path_option(*assemble_mode, "--reference", o.reference, "DIR",
                      "the recorded reference sets")
      ->required();
  assemble_mode
      ->add_option("--variant", o.variants, "a recorded variant and its label (repeatable)")
      ->type_name("DIR LABEL")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)  // one --variant per variant
      ->check(header_text().application_index(1))
      ->required();
  add_header_option(*assemble_mode, "--reason", "TEXT", "why the golden sets are regenerated",
                    o.reason);
  add_header_option(*assemble_mode, "--date", "DATE", "the date of the regeneration", o.date);
  pa::add_out_option(*assemble_mode, o.out)->required();

  CLI::App* compare_mode = app.add_subcommand("compare", kCompare);
  pa::set_help(*compare_mode, kFooter);
  compare_mode->group("Modes");
  pa::add_path_option(*compare_mode, "--golden", o.golden, "DIR", "the golden folder");
  pa::add_path_option(*compare_mode, "--only", o.only, "NAME", "only the set NAME");
  pa::add_out_option(*compare_mode, o.out);

  pa::parse(app, argc, argv);
  if (record_mode->parsed()) return record(o);
  if (assemble_mode->parsed()) return assemble(o);
  return compare(o);
}

}  // namespace

int main(int argc, char** argv) {
  return puma::analysis::run_main("golden_traces", [&] { return run(argc, argv); });
}
