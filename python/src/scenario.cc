// Scenario files as JSON text (the package's scenario functions parse it), and
// their 3-D view.

#include "actpoly/scenario/scenario.h"

#include "actpoly/scenario/analysis.h"
#include "actpoly/scenario/trajectory_view.h"
#include "bindings.h"

namespace actpoly::python {

void BindScenario(py::module_& m) {
  m.def(
      "_analyze_scenario_json", [](const std::string& path) { return AnalysisJson(Analyze(LoadScenario(path))); },
      "path"_a);
  m.def(
      "_scenario_json", [](const std::string& path) { return ScenarioJson(LoadScenario(path)); }, "path"_a);
  m.def("_save_scenario_json", &SaveScenario, "json_text"_a, "path"_a);
  m.def(
      "_view",
      [](const std::string& path, const std::string& page, const std::string& three_js) {
        WriteSceneView(FileScene(path), page, three_js);
      },
      "path"_a, "page"_a, "three_js"_a);
}

}  // namespace actpoly::python
