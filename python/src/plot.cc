// Figures drawn by the library's cairo plots (PNG or SVG by the extension).

#include "actpoly/backends/conversion.h"
#include "actpoly/plot/force_polytope_plot.h"
#include "actpoly/plot/region_plot.h"
#include "actpoly/wrench/feasible_region.h"
#include "bindings.h"

namespace actpoly::python {

void BindPlot(py::module_& m) {
  m.def(
      "plot_regions",
      [](const std::string& path, const std::map<std::string, Region>& regions, const py::object& feet,
         const std::optional<Eigen::Vector2d>& com, const std::string& title) {
        RegionPlot plot;
        plot.title = title;
        for (const auto& [label, region] : regions) {
          if (region.status != Region::Status::kOk) continue;
          plot.regions.push_back({label, region.vertices, RegionColour(label.substr(0, label.find(' ')))});
        }
        if (!feet.is_none()) {
          const auto list = FeetArgument(feet);
          plot.feet.resize(2, static_cast<Eigen::Index>(list.size()));
          for (std::size_t i = 0; i < list.size(); ++i) {
            plot.feet.col(static_cast<Eigen::Index>(i)) = list[i].second.head<2>();
            plot.foot_names.push_back(list[i].first);
          }
        }
        plot.com = com;
        if (com) plot.com_label = "CoM";
        DrawRegionPlot(plot, path);
      },
      "path"_a, "regions"_a, "feet"_a = py::none(), "com"_a = py::none(), "title"_a = "",
      Doc(R"doc(Draws CoM regions from above (x forward, y left), with the feet and the CoM.

Parameters
----------
path : str
    The file, .png or .svg.
regions : dict
    {label: Region}; a label starting with "feasible", "support" or
    "actuation" takes that region's colour. Regions that are not "ok" are
    left out.
feet : dict or list of pairs, optional
    Foot positions to mark, as for `robot_stance` (only x, y are drawn).
com : (2,) array, optional
    The CoM (x, y) to mark, m.
title : str, default ""
    The figure's title.

Returns
-------
None
)doc")
          .c_str());
  m.def(
      "plot_force_polytope",
      [](const std::string& path, const Conversion& polytope, const std::optional<Eigen::MatrixXd>& cone_edges,
         const std::string& title) {
        if (!polytope.v_rep || polytope.v_rep->ambient_dimension() != 3 || !polytope.succeeded()) {
          throw std::invalid_argument(
              "plot_force_polytope: polytope must be a 3-D force set with its vertices, got "
              "status " +
              std::string(ToString(polytope.status)));
        }
        ForcePolytopePlot plot;
        plot.title = title;
        plot.vertices = polytope.v_rep->vertices();
        plot.facets = polytope.incidence.facet_vertices;
        if (cone_edges) plot.cone_edges = ColumnsArgument(*cone_edges, 3, "cone_edges");
        DrawForcePolytopePlot(plot, path);
      },
      "path"_a, "polytope"_a, "cone_edges"_a = py::none(), "title"_a = "",
      R"doc(Draws a leg's force polytope: a 3-D view and its xz and yz projections.

Parameters
----------
path : str
    The file, .png or .svg.
polytope : Conversion
    A 3-D force set with its incidence (`Stance.feasible_forces`,
    `Stance.actuation`, `actuation_polytope`), N.
cone_edges : (3, k) array, optional
    The friction pyramid's edges to draw (`Stance.cone_edges`).
title : str, default ""
    The figure's title.

Returns
-------
None
)doc");
}

}  // namespace actpoly::python
