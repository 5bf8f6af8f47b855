#include "actpoly/plot/scene_view.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include "scene_view_page.h"

namespace actpoly {
namespace {

std::string Read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument(std::string("three.js is not at ")
                                    .append(path.string())
                                    .append(" (install Debian's libjs-three, or give the folder that has it)"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// JSON by hand: the scene has numbers, strings and arrays only.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out.append(1, '\\').append(1, c);
    } else if (c == '<') {
      out.append("\\u003c");  // never "</script>" inside the script
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
      out.append(escaped);
    } else {
      out.append(1, c);
    }
  }
  return out + "\"";
}

std::string Number(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("a scene view cannot draw a non-finite coordinate");
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

std::string Triple(double a, double b, double c) {
  return std::string("[").append(Number(a)).append(",").append(Number(b)).append(",").append(Number(c)).append("]");
}

std::string Rgb(const std::array<double, 3>& rgb) { return Triple(rgb[0], rgb[1], rgb[2]); }

std::string Point(const Eigen::Vector3d& p) { return Triple(p.x(), p.y(), p.z()); }

template <typename T, typename F>
std::string List(const std::vector<T>& items, F&& each) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out.append(i ? "," : "").append(each(items[i]));
  return out + "]";
}

std::string Points(const Eigen::Matrix3Xd& points) {
  std::string out = "[";
  for (Eigen::Index j = 0; j < points.cols(); ++j) out.append(j ? "," : "").append(Point(points.col(j)));
  return out + "]";
}

// {"key":value,...} from (key, JSON value) pairs.
std::string Object(std::initializer_list<std::pair<const char*, std::string>> fields) {
  std::string out = "{";
  for (const auto& [key, value] : fields)
    out.append(out.size() > 1 ? "," : "").append(Quoted(key)).append(":").append(value);
  return out + "}";
}

std::string Triangle(const std::array<int, 3>& t) {
  return std::string("[")
      .append(std::to_string(t[0]))
      .append(",")
      .append(std::to_string(t[1]))
      .append(",")
      .append(std::to_string(t[2]))
      .append("]");
}

std::string MeshJson(const SceneMesh& m) {
  for (const auto& t : m.triangles) {
    for (const int i : t) {
      if (i < 0 || i >= m.vertices.cols()) throw std::invalid_argument("scene mesh: a vertex index out of range");
    }
  }
  if (!m.labels.empty() && m.labels.size() != m.triangles.size()) {
    throw std::invalid_argument("scene mesh: one label per triangle, or none");
  }
  return Object({{"layer", Quoted(m.layer)},
                 {"vertices", Points(m.vertices)},
                 {"triangles", List(m.triangles, Triangle)},
                 {"labels", List(m.labels, Quoted)},
                 {"rgb", Rgb(m.rgb)},
                 {"opacity", Number(m.opacity)}});
}

std::string LineJson(const SceneLine& l) {
  return Object({{"layer", Quoted(l.layer)},
                 {"label", Quoted(l.label)},
                 {"points", Points(l.points)},
                 {"rgb", Rgb(l.rgb)},
                 {"closed", l.closed ? "true" : "false"}});
}

std::string PointJson(const ScenePoint& p) {
  return Object({{"layer", Quoted(p.layer)},
                 {"label", Quoted(p.label)},
                 {"position", Point(p.position)},
                 {"rgb", Rgb(p.rgb)},
                 {"radius", Number(p.radius)}});
}

std::string FrameJson(const SceneFrame& f) {
  return Object({{"t", Number(f.t)},
                 {"feasible", f.feasible ? "true" : "false"},
                 {"margin", std::isfinite(f.margin) ? Number(f.margin) : "null"},
                 {"caption", Quoted(f.caption)},
                 {"meshes", List(f.meshes, MeshJson)},
                 {"lines", List(f.lines, LineJson)},
                 {"points", List(f.points, PointJson)}});
}

std::string SceneJson(const SceneView& scene) {
  for (std::size_t k = 1; k < scene.frames.size(); ++k) {
    if (!(scene.frames[k].t > scene.frames[k - 1].t)) throw std::invalid_argument("scene frames: t must increase");
  }
  return Object({{"title", Quoted(scene.title)},
                 {"legend", List(scene.legend, Quoted)},
                 {"meshes", List(scene.meshes, MeshJson)},
                 {"lines", List(scene.lines, LineJson)},
                 {"points", List(scene.points, PointJson)},
                 {"frames", List(scene.frames, FrameJson)}});
}

}  // namespace

void WriteSceneView(const SceneView& scene, const std::string& path, const std::string& three_js_dir) {
  const std::filesystem::path dir(three_js_dir);
  const std::string three = Read(dir / "three.min.js");
  const std::string controls = Read(dir / "examples" / "js" / "controls" / "OrbitControls.js");
  std::string page = internal::kScenePageHead;
  page.append("<script>\n").append(three).append("\n</script>\n<script>\n").append(controls);
  page.append("\n</script>\n<script>\nconst SCENE = ").append(SceneJson(scene)).append(";\n");
  page.append(internal::kScenePageScript).append("</script>\n</body></html>\n");
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << page) || !out.flush()) {
    throw std::invalid_argument(std::string("could not write '").append(path).append("'"));
  }
}

}  // namespace actpoly
