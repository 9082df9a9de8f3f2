// Scenarios and the closed-loop simulation: a scenario is read by the library's own loader
// (file, or JSON text built from a Python dict), so every error is the message `puma sim`
// prints (file, key, range); simulate() runs the experiment layer `puma sim` runs
// (lib/puma560/experiment) and gives its summary.json text and its trace.csv columns.
#include <algorithm>
#include <filesystem>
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

// One run: summary.json's text and the trace, column k of trace.csv in row k.
struct Run {
  std::string summary_json;
  std::vector<double> trace;  // kTraceColumnCount x samples, column-major by name
  std::size_t samples = 0;
};

Run run(const ScenarioHandle& s) {
  const Experiment e = make_experiment(s.scenario, s.base_dir);
  const ExperimentResult r = run_experiment(e);
  Run out{.summary_json = summary_json(e, r), .trace = {}, .samples = r.rows.size()};
  out.trace.resize(kTraceColumnCount * out.samples);
  for (std::size_t i = 0; i < out.samples; ++i) {
    const auto values = trace_column_values(r.rows[i]);
    for (std::size_t k = 0; k < kTraceColumnCount; ++k) out.trace[k * out.samples + i] = values[k];
  }
  return out;
}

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

std::vector<py::tuple> simulate_many(const std::vector<ScenarioHandle>& scenarios, int threads) {
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: one per core)");
  std::vector<Run> runs(scenarios.size());
  {
    py::gil_scoped_release release;
    const int n =
        threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    analysis::parallel_for(
        scenarios.size(), n, [&](std::size_t i) { runs[i] = run(scenarios[i]); }, 1);
  }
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
            return ScenarioHandle{.scenario = default_scenario(task_from(task), controller),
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
