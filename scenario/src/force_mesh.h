#pragma once

// Force sets as meshes for the 3-D views: a converted 3-D set's facets,
// each fanned into triangles named by the facet.

#include <Eigen/Core>
#include <functional>
#include <string>

#include "actpoly/backends/backend.h"
#include "actpoly/plot/scene_view.h"

namespace actpoly::internal {

/** Whether `set` is a converted full-dimensional 3-D polytope to draw. */
bool Drawable(const Conversion& set);

/** The scale (m per N) that draws the largest force set, `extent` N across,
 * `size` m across (1e-3 when there is none), with the legend line that says
 * so added to `scene`: "forces at 2417 N per m (the largest WHAT 604 N
 * across)". */
double ForceScale(double extent, double size, const std::string& what, SceneView& scene);

/** The facets of `set` (Drawable) as a mesh at `origin`, `scale` m per N:
 * each facet's vertices (its incidence) ordered around it and fanned, each
 * triangle named label(a), a the facet's outward unit normal. */
SceneMesh FacetMesh(const Conversion& set, const Eigen::Vector3d& origin, double scale,
                    const std::function<std::string(const Eigen::Vector3d& a)>& label);

}  // namespace actpoly::internal
