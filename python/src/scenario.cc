// Scenario files: the RESULT.json document as text (actpoly.analyze_scenario parses it).

#include "bindings.h"

#include "actpoly/scenario/analysis.h"
#include "actpoly/scenario/scenario.h"

namespace actpoly::python {

void BindScenario(py::module_& m) {
  // Scenario files: the RESULT.json document as text (actpoly.analyze_scenario parses it).
  m.def(
      "analyze_scenario_json", [](const std::string& path) { return AnalysisJson(Analyze(LoadScenario(path))); },
      "path"_a);
  m.def(
      "scenario_json", [](const std::string& path) { return ScenarioJson(LoadScenario(path)); }, "path"_a,
      "the scenario file with every default written out");
  m.def("save_scenario_json", &SaveScenario, "json_text"_a, "path"_a,
        "validates the scenario text, then writes it (nothing is written when it is invalid)");
}

}  // namespace actpoly::python
