// The parameters many calls share, written once: a docstring names one as
// {name} on a line of its own and Doc() puts the paragraph in its place.

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

#include "bindings.h"

namespace actpoly::python {
namespace {

struct SharedParameter {
  std::string_view name;
  std::string_view text;
};

constexpr std::array kSharedParameters = {
    SharedParameter{"backend", R"(backend : str, default "dd"
    The H/V conversion backend, one of `known_backends()`: "dd" (actpoly's
    double description, exact where floats cannot decide), "cdd",
    "cdd_exact", "qhull", "cgal", "cgal_exact".)"},
    SharedParameter{"stance", R"(stance : Stance
    The contacts: positions, force sets, friction cones.)"},
    SharedParameter{"robot", R"(robot : Robot
    The robot (`make_hyq`, `load_urdf_robot`, or `Robot` of legs).)"},
    SharedParameter{"feet", R"(feet : dict or list of pairs
    The feet in contact, {"LF": [x, y, z], ...} or [("LF", [x, y, z]), ...],
    world positions in m.)"},
    SharedParameter{"mass", R"(mass : float
    The robot's mass, kg.)"},
    SharedParameter{"friction", R"(friction : FrictionCone, default FrictionCone()
    The linearised friction cone of every foot (the inner pyramid of mu = 0.8).)"},
    SharedParameter{"include_leg_gravity", R"(include_leg_gravity : bool, default True
    Whether the legs' own gravity torques g(q) take part of the torque limits.)"},
    SharedParameter{"reference_point", R"(reference_point : (3,) array, default zeros
    O, the point (world frame, m) the wrenches' moments are taken about.)"},
    SharedParameter{"gravity", R"(gravity : (3,) array, default [0, 0, -9.81]
    The gravity vector in the frame of the feet, m/s^2 (for a tilted base,
    the world's gravity as the base sees it); the legs' own gravity torques
    are taken under it too.)"},
    SharedParameter{"wrench", R"(wrench : (6,) array
    The wrench about O, [N; N m].)"},
    SharedParameter{"tol", R"(tol : float, default 1e-9
    Allowed violation, relative to the scale of the rows.)"},
    SharedParameter{"characteristic_length", R"(characteristic_length : float, default 1.0
    L (m): moments are compared as m / L, so that margins are in N.)"},
};

}  // namespace

std::string Doc(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
    if (line.size() > 2 && line.front() == '{' && line.back() == '}') {
      const std::string_view name = line.substr(1, line.size() - 2);
      const auto* shared = std::find_if(kSharedParameters.begin(), kSharedParameters.end(),
                                        [&](const SharedParameter& p) { return p.name == name; });
      if (shared == kSharedParameters.end()) throw std::logic_error("no shared parameter {" + std::string(name) + "}");
      out.append(shared->text).append("\n");
    } else {
      out.append(line).append(end == std::string_view::npos ? "" : "\n");
    }
  }
  return out;
}

}  // namespace actpoly::python
