// The experiments from Python: replicate, navigate and compare as library
// calls (no files written), each returning its summary.json as text (the
// Python layer parses it). The GIL is released while they run.
#include <pybind11/stl.h>

#include <string>

#include "core/data_dir.h"
#include "experiments/compare/compare_sweep.h"
#include "experiments/replicate/replicate_config.h"
#include "experiments/replicate/replicate_experiment.h"
#include "experiments/replicate/replicate_summary.h"
#include "navigation/navigation_config.h"
#include "navigation/navigation_summary.h"
#include "navigation/run_navigation.h"
#include "navigation/scenario.h"
#include "python/bindings/bindings.h"

namespace volohm::python {
namespace {

namespace py = pybind11;

std::string Replicate(const std::string& config) {
  replicate::ReplicateOptions options;
  if (!config.empty())
    replicate::ApplyReplicateConfig(config, "config", options);
  py::gil_scoped_release release;
  const replicate::ReplicateResult result = replicate::RunReplicate(options);
  return replicate::SummaryToJson(result, replicate::Summarize(result)).dump();
}

std::string Navigate(const std::string& scenario, const std::string& config,
                     const std::string& data_dir) {
  navigation::NavOptions options;
  options.scenario = navigation::ResolveScenario(
      scenario, data_dir.empty() ? core::DefaultDataDir() : data_dir);
  if (!config.empty()) navigation::ApplyNavConfig(config, "config", options);
  options.Validate();
  py::gil_scoped_release release;
  return navigation::NavigateSummaryJson(navigation::RunNavigation(options))
      .dump();
}

std::string Compare(compare::SweepOptions options) {  // a copy: no GIL
  py::gil_scoped_release release;
  return compare::RunSweep(options).ToJson().dump();
}

}  // namespace

void BindExperiments(py::module_& m) {
  m.def("replicate", &Replicate, py::arg("config"));
  m.def("navigate", &Navigate, py::arg("scenario"), py::arg("config"),
        py::arg("data_dir"));
  py::class_<compare::SweepOptions>(m, "CompareOptions")
      .def(py::init<>())
      .def_readwrite("suite", &compare::SweepOptions::suite)
      .def_readwrite("scenarios", &compare::SweepOptions::scenarios)
      .def_readwrite("controllers", &compare::SweepOptions::controllers)
      .def_readwrite("trials", &compare::SweepOptions::trials)
      .def_readwrite("seed", &compare::SweepOptions::seed)
      .def_readwrite("threads", &compare::SweepOptions::threads)
      .def_readwrite("episodes", &compare::SweepOptions::episodes)
      .def_readwrite("notify", &compare::SweepOptions::notify)
      .def_readwrite("config", &compare::SweepOptions::config)
      .def_readwrite("data_dir", &compare::SweepOptions::data_dir);
  m.def("compare", &Compare, py::arg("options"));
}

}  // namespace volohm::python
