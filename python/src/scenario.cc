// Scenario files as JSON text; the package's scenario functions parse it.

#include "actpoly/scenario/scenario.h"

#include "actpoly/scenario/analysis.h"
#include "bindings.h"

namespace actpoly::python {

void BindScenario(py::module_& m) {
  m.def(
      "_analyze_scenario_json", [](const std::string& path) { return AnalysisJson(Analyze(LoadScenario(path))); },
      "path"_a);
  m.def(
      "_scenario_json", [](const std::string& path) { return ScenarioJson(LoadScenario(path)); }, "path"_a);
  m.def("_save_scenario_json", &SaveScenario, "json_text"_a, "path"_a);
}

}  // namespace actpoly::python
