#include "force_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace actpoly::internal {
namespace {

// A convex facet's vertex columns in counter-clockwise order seen along +a.
std::vector<int> AroundFacet(const Eigen::Matrix3Xd& V, std::vector<int> members, const Eigen::Vector3d& a) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const int j : members) centre += V.col(j) / static_cast<double>(members.size());
  const Eigen::Vector3d u = a.unitOrthogonal(), v = a.cross(u);
  std::sort(members.begin(), members.end(), [&](int i, int j) {
    const Eigen::Vector3d di = V.col(i) - centre, dj = V.col(j) - centre;
    return std::atan2(di.dot(v), di.dot(u)) < std::atan2(dj.dot(v), dj.dot(u));
  });
  return members;
}

}  // namespace

double ForceScale(double extent, double size, const std::string& what, SceneView& scene) {
  const double scale = extent > 0.0 ? size / extent : 1e-3;
  char legend[128];
  std::snprintf(legend, sizeof legend, "forces at %.0f N per m (the largest %s %.0f N across)", 1.0 / scale,
                what.c_str(), extent);
  scene.legend.push_back(legend);
  return scale;
}

bool Drawable(const Conversion& set) {
  return set.status == ConversionStatus::kOk && set.v_rep && set.h_rep && set.v_rep->vertices().cols() >= 4 &&
         set.dimension() == 3;
}

SceneMesh FacetMesh(const Conversion& set, const Eigen::Vector3d& origin, double scale,
                    const std::function<std::string(const Eigen::Vector3d& a)>& label) {
  SceneMesh mesh;
  const Eigen::Matrix3Xd V = set.v_rep->vertices();
  mesh.vertices = (scale * V).colwise() + origin;
  for (int r = 0; r < set.h_rep->num_inequalities(); ++r) {
    const Eigen::Vector3d a = set.h_rep->A().row(r).transpose();
    const std::vector<int> ring = AroundFacet(V, set.incidence.facet_vertices[r], a);
    const std::string name = label(a);
    for (std::size_t k = 1; k + 1 < ring.size(); ++k) {
      mesh.triangles.push_back({ring[0], ring[k], ring[k + 1]});
      mesh.labels.push_back(name);
    }
  }
  return mesh;
}

}  // namespace actpoly::internal
