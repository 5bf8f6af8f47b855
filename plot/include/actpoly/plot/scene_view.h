#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace actpoly {

/** A triangle mesh of a scene, in m: a polytope's facets, each triangle
 * carrying the name of the facet it is part of (shown on hover). */
struct SceneMesh {
  std::string layer;                          ///< the toggle it belongs to
  Eigen::Matrix3Xd vertices;                  ///< m
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside
  std::vector<std::string> labels;            ///< per triangle (empty: none)
  std::array<double, 3> rgb = {0.1, 0.65, 0.2};
  double opacity = 0.35;
};

/** A polyline (closed when `closed`), in m. */
struct SceneLine {
  std::string layer;
  std::string label;
  Eigen::Matrix3Xd points;
  std::array<double, 3> rgb = {0.1, 0.1, 0.1};
  bool closed = false;
};

/** A marked point, in m. */
struct ScenePoint {
  std::string layer;
  std::string label;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::array<double, 3> rgb = {0.8, 0.1, 0.1};
  double radius = 0.015;  ///< m
};

/** One time step of an animated scene: what is drawn then (in layers, as
 * the still parts), and its verdict for the margin plot and the caption. */
struct SceneFrame {
  double t = 0.0;  ///< s
  bool feasible = true;
  double margin = 0.0;  ///< N; not finite: none (no forces make the wrench)
  std::string caption;  ///< e.g. "t = 0.35 s: infeasible, LH joint 0 torque at its minimum beyond its limit"
  std::vector<SceneMesh> meshes;
  std::vector<SceneLine> lines;
  std::vector<ScenePoint> points;
};

/** A 3-D scene for the browser: meshes, lines and points in layers that
 * each have a toggle, a title and a legend (e.g. the force scale); with
 * frames, a motion (a time slider, play, and the margin against time). */
struct SceneView {
  std::string title;
  std::vector<std::string> legend;  ///< lines under the title
  std::vector<SceneMesh> meshes;
  std::vector<SceneLine> lines;
  std::vector<ScenePoint> points;
  std::vector<SceneFrame> frames;  ///< in increasing t; empty: a still scene
};

/**
 * Writes `scene` as one self-contained HTML file: three.js (Debian's
 * libjs-three, from `three_js_dir`, inlined) with its orbit controls, the
 * scene as JSON, a toggle per layer and the name of the facet under the
 * mouse. With frames: one frame shown at a time, chosen by a slider or
 * played at real speed (the play button, or `#play` in the URL; `#frame=K`
 * opens at frame K), its caption, and the margin against time under the
 * scene with the infeasible samples shaded and a cursor at the frame. It
 * needs no network and opens from file://. When drawn, the page sets
 * `window.actpolyReady` and the text of `#actpoly-status` to "ready" (or to
 * the error it met); playing, it keeps `window.actpolyRenderMs`, the median
 * time a frame took to render.
 * @throws std::invalid_argument when three.js is not in `three_js_dir`
 * (naming the package), a mesh index is out of range, or the file cannot be
 * written.
 */
void WriteSceneView(const SceneView& scene, const std::string& path, const std::string& three_js_dir);

/** Where Debian's libjs-three puts three.js (the default three_js_dir). */
inline constexpr const char* kDebianThreeJsDir = "/usr/share/javascript/three";

}  // namespace actpoly
