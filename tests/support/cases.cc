#include "cases.h"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <random>

namespace actpoly::testing {
namespace {

Eigen::MatrixXd CubeVertices(int d, double half) {
  Eigen::MatrixXd V(d, 1 << d);
  for (int j = 0; j < (1 << d); ++j) {
    for (int i = 0; i < d; ++i) V(i, j) = ((j >> i) & 1) ? half : -half;
  }
  return V;
}

HPolytope Cube(int d, double half) {
  return HPolytope::MakeBox(Eigen::VectorXd::Constant(d, -half), Eigen::VectorXd::Constant(d, half));
}

ConformanceCase HCase(std::string name, HPolytope h, int vertices, int rays, int facets, int dimension) {
  ConformanceCase c;
  c.name = std::move(name);
  c.h_input = true;
  c.h = std::move(h);
  c.vertices = vertices;
  c.rays = rays;
  c.facets = facets;
  c.dimension = dimension;
  return c;
}

ConformanceCase VCase(std::string name, VPolytope v, int vertices, int rays, int facets, int dimension) {
  ConformanceCase c;
  c.name = std::move(name);
  c.h_input = false;
  c.v = std::move(v);
  c.vertices = vertices;
  c.rays = rays;
  c.facets = facets;
  c.dimension = dimension;
  return c;
}

// Facets of a 3-polytope known by its vertices: rows tight at three affinely
// independent ones.
int CountFacets3(const HPolytope& P, const Eigen::MatrixXd& V, double tol) {
  int facets = 0;
  for (int i = 0; i < P.num_inequalities(); ++i) {
    Eigen::MatrixXd on(3, 0);
    for (Eigen::Index j = 0; j < V.cols(); ++j) {
      if (std::abs(P.b()(i) - P.A().row(i).dot(V.col(j))) <= tol) {
        on.conservativeResize(3, on.cols() + 1);
        on.col(on.cols() - 1) = V.col(j);
      }
    }
    if (on.cols() < 3) continue;
    const Eigen::MatrixXd differences = on.rightCols(on.cols() - 1).colwise() - on.col(0);
    if (Eigen::FullPivLU<Eigen::MatrixXd>(differences).setThreshold(1e-9).rank() == 2) ++facets;
  }
  return facets;
}

}  // namespace

Eigen::MatrixXd CrossPolytopeRows(int d) {
  Eigen::MatrixXd A(1 << d, d);
  for (int s = 0; s < (1 << d); ++s) {
    for (int i = 0; i < d; ++i) A(s, i) = ((s >> i) & 1) ? 1.0 : -1.0;
  }
  return A;
}

HPolytope MakeLegCone(int edges, double scale) {
  Eigen::Matrix3d J;
  J << 0.30, -0.05, 0.12,  //
      0.04, 0.28, -0.06,   //
      -0.10, 0.09, 0.31;
  const Eigen::Vector3d tau_max(50.0, 100.0, 100.0);
  const double mu = 0.8 * std::cos(std::numbers::pi / edges);
  Eigen::MatrixXd A(6 + edges, 3);
  Eigen::VectorXd b(6 + edges);
  A.topRows(3) = J.transpose();
  A.middleRows(3, 3) = -J.transpose();
  b.head(6) << scale * tau_max, scale * tau_max;
  for (int j = 0; j < edges; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / edges;
    A.row(6 + j) << std::cos(theta), std::sin(theta), -mu;
    b(6 + j) = 0.0;
  }
  return HPolytope(A, b);
}

Eigen::MatrixXd BruteForceVertices3(const HPolytope& P, double tol) {
  std::vector<Eigen::Vector3d> found;
  const int m = P.num_inequalities();
  for (int i = 0; i < m; ++i) {
    for (int j = i + 1; j < m; ++j) {
      for (int k = j + 1; k < m; ++k) {
        Eigen::Matrix3d M;
        M << P.A().row(i), P.A().row(j), P.A().row(k);
        const Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
        if (std::abs(M.determinant()) < 1e-12) continue;
        const Eigen::Vector3d x = lu.solve(Eigen::Vector3d(P.b()(i), P.b()(j), P.b()(k)));
        if ((P.A() * x - P.b()).maxCoeff() > tol) continue;
        bool duplicate = false;
        for (const Eigen::Vector3d& y : found) duplicate |= (x - y).norm() <= tol;
        if (!duplicate) found.push_back(x);
      }
    }
  }
  Eigen::MatrixXd V(3, static_cast<Eigen::Index>(found.size()));
  for (std::size_t j = 0; j < found.size(); ++j) V.col(static_cast<Eigen::Index>(j)) = found[j];
  return V;
}

Eigen::MatrixXd SpherePoints(int dimension, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd V(dimension, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < dimension; ++i) V(i, j) = normal(rng);
    V.col(j).normalize();
  }
  return V;
}

Eigen::MatrixXd ZonotopeSums(const Eigen::MatrixXd& generators) {
  const Eigen::Index n = generators.cols();
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(generators.rows(), Eigen::Index{1} << n);
  for (Eigen::Index s = 0; s < V.cols(); ++s) {
    for (Eigen::Index j = 0; j < n; ++j) V.col(s) += ((s >> j) & 1 ? 1.0 : -1.0) * generators.col(j);
  }
  return V;
}

Eigen::MatrixXd WrenchSums(int legs, unsigned seed, Eigen::MatrixXd* generators) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  std::uniform_real_distribution<double> entry(-0.35, 0.35);
  std::uniform_real_distribution<double> torque(80.0, 120.0);
  const double x[4] = {0.35, 0.35, -0.35, -0.35};
  const double y[4] = {0.2, -0.2, 0.2, -0.2};
  Eigen::MatrixXd G_all(6, 3 * legs);
  for (int leg = 0; leg < legs; ++leg) {
    const Eigen::Vector3d p(x[leg] + jitter(rng), y[leg] + jitter(rng), -0.5 + jitter(rng));
    Eigen::Matrix3d J;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) J(i, j) = entry(rng) + (i == j ? 0.3 : 0.0);
    }
    // The force parallelepiped { f : |Jᵀ f| ≤ τ } has the generators
    // J⁻ᵀ τ_j e_j; the wrench map G = [I; [p]×] takes them to R⁶.
    const Eigen::Matrix3d force_generators =
        J.transpose().inverse() * Eigen::Vector3d(torque(rng), torque(rng), torque(rng)).asDiagonal();
    Eigen::Matrix<double, 6, 3> G;
    G.topRows(3).setIdentity();
    G.bottomRows(3) << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
    G_all.middleCols(3 * leg, 3) = G * force_generators;
  }
  if (generators != nullptr) *generators = G_all;
  return ZonotopeSums(G_all);
}

Eigen::MatrixXd ZonotopeFacetNormals(const Eigen::MatrixXd& generators) {
  const int n = static_cast<int>(generators.cols());
  std::vector<Eigen::VectorXd> normals;
  std::vector<int> subset(5);
  // All 5-subsets in lexicographic order.
  for (int i = 0; i < 5; ++i) subset[i] = i;
  while (true) {
    Eigen::MatrixXd S(6, 5);
    for (int i = 0; i < 5; ++i) S.col(i) = generators.col(subset[i]).normalized();
    // The generalised cross product: the cofactors of [S | e_k].
    Eigen::VectorXd u(6);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 6> M;
      M << S, Eigen::VectorXd::Unit(6, k);
      u(k) = M.determinant();
    }
    if (u.norm() > 1e-9) {
      u.normalize();
      bool parallel = false;
      for (const Eigen::VectorXd& v : normals) parallel |= (u - v).norm() < 1e-10 || (u + v).norm() < 1e-10;
      if (!parallel) normals.push_back(u);
    }
    int i = 4;
    while (i >= 0 && subset[i] == n - 5 + i) --i;
    if (i < 0) break;
    ++subset[i];
    for (int j = i + 1; j < 5; ++j) subset[j] = subset[j - 1] + 1;
  }
  Eigen::MatrixXd both(6, 2 * static_cast<Eigen::Index>(normals.size()));
  for (std::size_t j = 0; j < normals.size(); ++j) {
    both.col(static_cast<Eigen::Index>(2 * j)) = normals[j];
    both.col(static_cast<Eigen::Index>(2 * j + 1)) = -normals[j];
  }
  return both;
}

void PrintTo(const ConformanceCase& c, std::ostream* os) { *os << c.name; }

std::vector<ConformanceCase> ConformanceCases() {
  std::vector<ConformanceCase> cases;
  for (const int d : {2, 3, 4}) {
    cases.push_back(HCase("cube_h_" + std::to_string(d), Cube(d, 1.0), 1 << d, 0, 2 * d, d));
    cases.push_back(VCase("cube_v_" + std::to_string(d), VPolytope(CubeVertices(d, 1.0)), 1 << d, 0, 2 * d, d));
  }
  {
    // Simplex conv(0, e_1, …, e_4) and its H-rep x ≥ 0, Σx ≤ 1.
    const int d = 4;
    Eigen::MatrixXd V = Eigen::MatrixXd::Zero(d, d + 1);
    V.rightCols(d).setIdentity();
    cases.push_back(VCase("simplex_v", VPolytope(V), d + 1, 0, d + 1, d));
    Eigen::MatrixXd A(d + 1, d);
    A << -Eigen::MatrixXd::Identity(d, d), Eigen::RowVectorXd::Ones(d);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(d + 1);
    b(d) = 1.0;
    cases.push_back(HCase("simplex_h", HPolytope(A, b), d + 1, 0, d + 1, d));
  }
  {
    // Cross-polytope ±e_i in R⁴: 8 vertices, 2⁴ facets ±x₁ ± … ± x₄ ≤ 1.
    const int d = 4;
    Eigen::MatrixXd V(d, 2 * d);
    V << Eigen::MatrixXd::Identity(d, d), -Eigen::MatrixXd::Identity(d, d);
    cases.push_back(VCase("cross_polytope_v", VPolytope(V), 2 * d, 0, 1 << d, d));
    cases.push_back(HCase("cross_polytope_h",
                          HPolytope(CubeVertices(d, 1.0).transpose(), Eigen::VectorXd::Ones(1 << d)), 2 * d, 0, 1 << d,
                          d));
  }
  {
    // A zonotope of 4 generators in general position in R³:
    // n(n − 1) = 12 facets, n(n − 1) + 2 = 14 vertices of the 16 sums.
    Eigen::MatrixXd G(3, 4);
    G << 1, 0, 0, 1,  //
        0, 1, 0, 1,   //
        0, 0, 1, 1;
    cases.push_back(VCase("zonotope_v", VPolytope(ZonotopeSums(G)), 14, 0, 12, 3));
  }
  {
    // The friction pyramid |f_x| ≤ μ f_z, |f_y| ≤ μ f_z as a cone: its apex
    // and 4 edge rays; as a V-rep, the apex and the edges.
    Eigen::MatrixXd A(4, 3);
    A << 1, 0, -0.5, -1, 0, -0.5, 0, 1, -0.5, 0, -1, -0.5;
    cases.push_back(HCase("friction_pyramid_h", HPolytope(A, Eigen::VectorXd::Zero(4)), 1, 4, 4, 3));
    Eigen::MatrixXd R(3, 4);
    R << 0.5, -0.5, 0.5, -0.5, 0.5, 0.5, -0.5, -0.5, 1, 1, 1, 1;
    cases.push_back(VCase("friction_pyramid_v", VPolytope(Eigen::MatrixXd::Zero(3, 1), R), 1, 4, 4, 3));
  }
  {
    // The prism [−1, 1]² × [0, ∞): 4 vertices, the ray +z, 5 facets.
    Eigen::MatrixXd A(5, 3);
    A << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, -1;
    Eigen::VectorXd b(5);
    b << 1, 1, 1, 1, 0;
    cases.push_back(HCase("unbounded_prism_h", HPolytope(A, b), 4, 1, 5, 3));
    Eigen::MatrixXd V(3, 4);
    V << -1, 1, -1, 1, -1, -1, 1, 1, 0, 0, 0, 0;
    cases.push_back(VCase("unbounded_prism_v", VPolytope(V, Eigen::Vector3d::UnitZ()), 4, 1, 5, 3));
  }
  {
    // The strip |x| ≤ 1 in R², with the line along y: 2 points, the line as
    // ±e_y, 2 facets. (The DD once dropped both points of the V-rep: the line
    // rays lie on every facet and dominated them.)
    Eigen::MatrixXd A(2, 2);
    A << 1, 0, -1, 0;
    cases.push_back(HCase("strip_with_line_h", HPolytope(A, Eigen::Vector2d(1, 1)), 2, 2, 2, 2));
    Eigen::MatrixXd V(2, 2), R(2, 2);
    V << -1, 1, 0, 0;
    R << 0, 0, 1, -1;
    cases.push_back(VCase("strip_with_line_v", VPolytope(V, R), 2, 2, 2, 2));
  }
  {
    // The square [−1, 1]² × {0} in R³: 4 vertices, 4 facets, 1 equality.
    Eigen::MatrixXd V(3, 4);
    V << -1, 1, -1, 1, -1, -1, 1, 1, 0, 0, 0, 0;
    cases.push_back(VCase("square_in_r3_v", VPolytope(V), 4, 0, 4, 2));
    Eigen::MatrixXd A(4, 3);
    A << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0;
    cases.push_back(HCase("square_in_r3_h",
                          HPolytope(A, Eigen::VectorXd::Ones(4), Eigen::RowVector3d::UnitZ(), Eigen::VectorXd::Zero(1)),
                          4, 0, 4, 2));
    // The same square cut out by a pair of opposite inequalities instead.
    Eigen::MatrixXd A2(6, 3);
    A2 << A, Eigen::RowVector3d::UnitZ(), -Eigen::RowVector3d::UnitZ();
    Eigen::VectorXd b2(6);
    b2 << Eigen::VectorXd::Ones(4), 0, 0;
    cases.push_back(HCase("square_implicit_equality_h", HPolytope(A2, b2), 4, 0, 4, 2));
  }
  {
    // A segment in R⁶: 2 vertices, 2 facets, 5 equalities.
    Eigen::MatrixXd V(6, 2);
    V.col(0) << 1, 2, 3, 4, 5, 6;
    V.col(1) << -1, 0, 1, 0, -1, 2;
    cases.push_back(VCase("segment_in_r6_v", VPolytope(V), 2, 0, 2, 1));
  }
  {
    Eigen::MatrixXd A(2, 3);
    A << 1, 0, 0, -1, 0, 0;
    cases.push_back(HCase("empty_h", HPolytope(A, Eigen::Vector2d(0.0, -1.0)), 0, 0, 0, -1));
  }
  {
    const Eigen::MatrixXd cube = CubeVertices(3, 1.0);
    Eigen::MatrixXd twice(3, 16);
    twice << cube, cube;
    cases.push_back(VCase("duplicate_points_v", VPolytope(twice), 8, 0, 6, 3));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> inside(-0.99, 0.99);
    Eigen::MatrixXd many(3, 8 + 200);
    many.leftCols(8) = cube;
    for (Eigen::Index j = 8; j < many.cols(); ++j) many.col(j) << inside(rng), inside(rng), inside(rng);
    cases.push_back(VCase("interior_points_v", VPolytope(many), 8, 0, 6, 3));
    // Redundant rows: the cube's rows, each twice, plus x₁ ≤ 5.
    const HPolytope c = Cube(3, 1.0);
    Eigen::MatrixXd A(13, 3);
    A << c.A(), c.A(), Eigen::RowVector3d::UnitX();
    Eigen::VectorXd b(13);
    b << c.b(), c.b(), 5.0;
    cases.push_back(HCase("redundant_rows_h", HPolytope(A, b), 8, 0, 6, 3));
  }
  {
    // A sliver [0, 1]² × [0, 10⁻⁶]: still full-dimensional.
    cases.push_back(
        HCase("thin_sliver_h", HPolytope::MakeBox(Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1e-6)), 8, 0, 6, 3));
    Eigen::MatrixXd V = (CubeVertices(3, 0.5).array() + 0.5).matrix();
    V.row(2) *= 1e-6;
    cases.push_back(VCase("thin_sliver_v", VPolytope(V), 8, 0, 6, 3));
  }
  for (const double scale : {1e-3, 1e4}) {
    const std::string suffix = scale < 1 ? "1e-3" : "1e4";
    cases.push_back(HCase("cube_scaled_" + suffix + "_h", Cube(3, scale), 8, 0, 6, 3));
    cases.push_back(VCase("zonotope_scaled_" + suffix + "_v",
                          VPolytope(scale * ZonotopeSums(Eigen::MatrixXd::Identity(3, 3))), 8, 0, 6, 3));
  }
  for (const double scale : {1.0, 1e-3, 1e4}) {
    for (const int edges : {4, 8}) {
      const HPolytope leg = MakeLegCone(edges, scale);
      const Eigen::MatrixXd V = BruteForceVertices3(leg, 1e-9 * scale * 100);
      const std::string label = scale == 1.0 ? "1" : (scale < 1.0 ? "1e-3" : "1e4");
      cases.push_back(HCase("leg_cone" + std::to_string(edges) + "_scaled_" + label + "_h", leg,
                            static_cast<int>(V.cols()), 0, CountFacets3(leg, V, 1e-9 * scale * 100), 3));
    }
  }
  return cases;
}

}  // namespace actpoly::testing
