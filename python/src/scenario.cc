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
      "view",
      [](const std::string& path, const std::string& page, const std::string& three_js) {
        WriteSceneView(FileScene(path), page, three_js);
        return page;
      },
      "scenario"_a, "page"_a, "three_js"_a = kDebianThreeJsDir,
      R"doc(Draws a scenario or a motion in 3-D as one self-contained HTML page, as `actpoly view` does.

A scenario: the feet, friction pyramids, force polytopes P and F at the
feet (a facet names its limit under the mouse), the CoM and its required
force, and the regions. A trajectory file: the motion checked, one frame
per sample (the base, legs, contact forces, the CoM green or red by its
verdict) under a time slider and a play button, with the margin against
time. Each layer toggled, orbit controls (docs/view.md). In Jupyter, show
it with IPython.display.IFrame(page, 900, 600).

Parameters
----------
scenario : str
    The scenario (docs/scenario.md) or trajectory file (docs/trajectory.md).
page : str
    The HTML file to write.
three_js : str, default "/usr/share/javascript/three"
    The folder with three.min.js (Debian's libjs-three), inlined into the page.

Returns
-------
str
    `page`.
)doc");
}

}  // namespace actpoly::python
