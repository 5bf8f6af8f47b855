// actpoly's Python bindings (the `actpoly._actpoly` extension; the package
// `actpoly` re-exports it). numpy arrays in and out through pybind11/eigen;
// std::invalid_argument becomes ValueError with the same message.
#include "bindings.h"

PYBIND11_MODULE(_actpoly, m) {
  using namespace actpoly::python;
  m.doc() = "actpoly: exact actuation, feasible and contact wrench polytopes of legged robots";
  BindGeometry(m);
  BindBackends(m);
  BindLegs(m);
  BindStance(m);
  BindWrench(m);
  BindFeasibility(m);
  BindRegions(m);
  BindMotion(m);
  BindScenario(m);
  BindPlot(m);
  BindBatch(m);
}
