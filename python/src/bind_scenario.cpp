// Scenarios and the closed-loop simulation: a scenario is read by the library's own loader
// (file, or JSON text built from a Python dict), so every error is the message `puma sim`
// prints (file, key, range); simulate() runs the experiment layer `puma sim` runs
// (lib/puma560/experiment) and gives its summary.json text and its trace.csv columns.
#include <algorithm>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "parallel.hpp"  // analysis/common: the one thread pool of the project
#include "puma560/experiment/experiment.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::python {

namespace {

// A scenario and the folder its relative model path is taken from (the file's folder, as in
// `puma sim`).
struct ScenarioHandle {
  Scenario scenario;
  std::string base_dir;
};

ScenarioHandle load(const std::string& path) {
  return {.scenario = load_scenario_file(path),
          .base_dir = std::filesystem::path(path).parent_path().string()};
}

TaskKind task_from(const std::string& name) {
  if (name == "planar") return TaskKind::planar;
  if (name == "sphere") return TaskKind::sphere;
  throw py::value_error("task must be 'planar' or 'sphere', got '" + name + "'");
}

// The controllers the experiment layer builds (experiment.cpp), checked when the scenario is
// made rather than only when it is simulated.
const std::string& controller_from(const std::string& name) {
  if (name == "dnl_pid" || name == "passive_pid") return name;
  throw py::value_error("controller must be 'dnl_pid' or 'passive_pid', got '" + name + "'");
}

// One run: summary.json's text and the trace, column k of trace.csv in row k.
struct Run {
  std::string summary_json;
  std::vector<double> trace;  // kTraceColumnCount x samples, column-major by name
  std::size_t samples = 0;
};

Run run(const Experiment& e) {
  const ExperimentResult r = run_experiment(e);
  Run out{.summary_json = summary_json(e, r), .trace = {}, .samples = r.rows.size()};
  out.trace.resize(kTraceColumnCount * out.samples);
  for (std::size_t i = 0; i < out.samples; ++i) {
    const auto values = trace_column_values(r.rows[i]);
    for (std::size_t k = 0; k < kTraceColumnCount; ++k) out.trace[k * out.samples + i] = values[k];
  }
  return out;
}

Run run(const ScenarioHandle& s) { return run(make_experiment(s.scenario, s.base_dir)); }

py::tuple to_python(const Run& r) {
  const auto n = static_cast<py::ssize_t>(r.samples);
  py::array_t<double> trace({static_cast<py::ssize_t>(kTraceColumnCount), n}, r.trace.data());
  return py::make_tuple(r.summary_json, trace);
}

py::tuple simulate(const ScenarioHandle& s) {
  Run r;
  {
    py::gil_scoped_release release;
    r = run(s);
  }
  return to_python(r);
}

// The message of item i's error, prefixed with its index and name: in a sweep of scenarios
// built from dicts (all of origin "<dict>"), the library's message alone would not say which
// one cannot run. Other exceptions (std::bad_alloc, ...) pass unchanged.
[[noreturn]] void rethrow_naming(std::size_t i, const ScenarioHandle& s,
                                 const std::exception_ptr& error) {
  const std::string where = "scenarios[" + std::to_string(i) + "] ('" + s.scenario.name + "'): ";
  try {
    std::rethrow_exception(error);
  } catch (const ModelError& e) {
    throw ModelError(where + e.what());
  } catch (const ScenarioError& e) {
    throw ScenarioError(where + e.what());
  }
}

// f(i) for every item on `threads` threads; then the error of the smallest index that failed,
// if any, is raised with its index and name.
template <typename F>
void for_each_naming_errors(const std::vector<ScenarioHandle>& scenarios, int threads, F&& f) {
  std::vector<std::exception_ptr> errors(scenarios.size());
  {
    py::gil_scoped_release release;
    analysis::parallel_for(
        scenarios.size(), threads,
        [&](std::size_t i) {
          try {
            f(i);
          } catch (...) {
            errors[i] = std::current_exception();
          }
        },
        1);
  }
  for (std::size_t i = 0; i < errors.size(); ++i)
    if (errors[i]) rethrow_naming(i, scenarios[i], errors[i]);
}

// Every scenario is first made into its experiment (model file, controller, reachability: the
// checks `puma sim` makes before it runs), so that a sweep with one bad item fails before any
// simulation time is spent; then all run (see __init__.py's simulate_many).
std::vector<py::tuple> simulate_many(const std::vector<ScenarioHandle>& scenarios, int threads) {
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: one per core)");
  const int n =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::optional<Experiment>> experiments(scenarios.size());
  for_each_naming_errors(scenarios, n, [&](std::size_t i) {
    experiments[i].emplace(make_experiment(scenarios[i].scenario, scenarios[i].base_dir));
  });
  std::vector<Run> runs(scenarios.size());
  for_each_naming_errors(scenarios, n, [&](std::size_t i) { runs[i] = run(*experiments[i]); });
  std::vector<py::tuple> out;
  for (const Run& r : runs) out.push_back(to_python(r));
  return out;
}

std::vector<std::string> trace_columns() {
  const auto& names = trace_column_names();
  return {names.begin(), names.end()};
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioHandle>(m, "_Scenario")
      .def_static("load", &load, py::arg("path"))
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& origin, const std::string& base_dir) {
            return ScenarioHandle{.scenario = parse_scenario(text, origin), .base_dir = base_dir};
          },
          py::arg("text"), py::arg("origin"), py::arg("base_dir"))
      .def_static(
          "default",
          [](const std::string& task, const std::string& controller) {
            return ScenarioHandle{
                .scenario = default_scenario(task_from(task), controller_from(controller)),
                .base_dir = ""};
          },
          py::arg("task"), py::arg("controller"))
      .def("to_json", [](const ScenarioHandle& s) { return scenario_to_json(s.scenario); })
      .def_property_readonly("name", [](const ScenarioHandle& s) { return s.scenario.name; })
      .def_property_readonly("origin",
                             [](const ScenarioHandle& s) { return origin_of(s.scenario); })
      .def_readonly("base_dir", &ScenarioHandle::base_dir);
  m.def("_simulate", &simulate, py::arg("scenario"));
  m.def("_simulate_many", &simulate_many, py::arg("scenarios"), py::arg("threads"));
  m.def("_trace_columns", &trace_columns);
}

}  // namespace puma::python
