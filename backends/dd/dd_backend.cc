#include <algorithm>
#include <bit>
#include <cstdint>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "actpoly/backends/internal/canonical_form.h"
#include "actpoly/backends/internal/factories.h"
#include "actpoly/backends/internal/rational.h"
#include "actpoly/geometry/tolerances.h"
#include "double_description.h"

namespace actpoly::internal {
namespace {

// A cone problem { y ∈ R^D : M y ≥ 0 } in both arithmetics: the scaled,
// unit-normalised floating rows and the exact rows of the unscaled data.
struct ConeProblem {
  int m = 0;
  int D = 0;
  std::vector<double> rows;  // m × D, row-major, unit rows
  // m × D, row-major, of the unscaled data: built only for an exact run.
  std::function<std::vector<double>()> exact_rows;
};

// The DD with D fixed at compile time where the backends' cones have it (3-D
// sets homogenised: 4; 6-D: 7); its output, copied out of the run's scratch.
template <typename T, int kD>
DdOutput<T> RunConeIn(const std::vector<T>& M, int m, int D, DdArithmetic<T> arithmetic, std::uint64_t budget) {
  DoubleDescription<T, kD> dd(arithmetic);
  return dd.Run(M, m, D, budget);
}

template <typename T>
DdOutput<T> RunCone(const std::vector<T>& M, int m, int D, DdArithmetic<T> arithmetic, std::uint64_t budget) {
  switch (D) {
    case 4:
      return RunConeIn<T, 4>(M, m, D, arithmetic, budget);
    case 7:
      return RunConeIn<T, 7>(M, m, D, arithmetic, budget);
    default:
      return RunConeIn<T, 0>(M, m, D, arithmetic, budget);
  }
}

// docs/design.md §4 verification: every ray satisfies every row, its zero set is
// exactly the rows it makes numerically tight, and it is tight at ≥ D − 1
// rows (the tight count of an extreme ray). kD is D at compile time, or 0.
template <int kD>
std::string VerifyRays(const ConeProblem& cone, const DdOutput<double>& out) {
  const int D = kD > 0 ? kD : cone.D;
  const double tol = kRelativeVerificationTolerance;
  for (int r = 0; r < out.num_rays(); ++r) {
    const double* y = &out.rays[static_cast<std::size_t>(r) * D];
    const std::uint64_t* zero = &out.zero_sets[static_cast<std::size_t>(r) * out.words];
    int tight = 0;
    for (int w = 0; w < out.words; ++w) {
      // The rows of this word that y makes tight, as a mask, and the worst
      // violation among them.
      std::uint64_t mask = 0;
      double lowest = 0.0;
      const int end = std::min(cone.m, 64 * (w + 1));
      for (int i = 64 * w; i < end; ++i) {
        const double* row = &cone.rows[static_cast<std::size_t>(i) * D];
        double value = 0.0;
        for (int k = 0; k < D; ++k) value += row[k] * y[k];
        lowest = std::min(lowest, value);
        mask |= static_cast<std::uint64_t>(value <= tol) << (i % 64);
      }
      if (lowest < -tol) return "a ray violates a row by " + std::to_string(-lowest);
      if (mask != zero[w]) {
        const int i = 64 * w + std::countr_zero(mask ^ zero[w]);
        return "the zero set of a ray disagrees with row " + std::to_string(i);
      }
      tight += std::popcount(mask);
    }
    if (tight < D - 1) return "a ray is tight at only " + std::to_string(tight) + " rows";
  }
  return {};
}

std::string VerifyFloating(const ConeProblem& cone, const DdOutput<double>& out) {
  switch (cone.D) {
    case 4:
      return VerifyRays<4>(cone, out);
    case 7:
      return VerifyRays<7>(cone, out);
    default:
      return VerifyRays<0>(cone, out);
  }
}

// The cone rows as sets of the DD's rays (the transpose of its zero sets),
// row i at bits[i * words, (i + 1) * words).
struct RowSets {
  int words = 0;
  std::vector<std::uint64_t> bits;
  const std::uint64_t* row(int i) const { return &bits[static_cast<std::size_t>(i) * words]; }
  bool Has(int i, int ray) const { return (row(i)[ray / 64] >> (ray % 64)) & 1; }
  int Count(int i) const {
    int count = 0;
    for (int w = 0; w < words; ++w) count += std::popcount(row(i)[w]);
    return count;
  }
};

template <typename T>
RowSets RaySetsOfRows(const DdOutput<T>& out, int m) {
  RowSets sets;
  sets.words = (out.num_rays() + 63) / 64;
  sets.bits.assign(static_cast<std::size_t>(m) * sets.words, 0);
  for (int r = 0; r < out.num_rays(); ++r) {
    const std::uint64_t* zero = &out.zero_sets[static_cast<std::size_t>(r) * out.words];
    for (int w = 0; w < out.words; ++w) {
      for (std::uint64_t bits = zero[w]; bits != 0; bits &= bits - 1) {  // each row the ray is tight at
        const int i = 64 * w + std::countr_zero(bits);
        sets.bits[static_cast<std::size_t>(i) * sets.words + r / 64] |= std::uint64_t{1} << (r % 64);
      }
    }
  }
  return sets;
}

// The rows ≥ first whose ray sets are nonempty, maximal under inclusion among
// all rows, and first among equal ones. In a pointed cone the faces are
// determined by their rays, so these are the rows that define distinct facets
// (H→V), or the generators that are extreme (V→H, where the cone's "rows" are
// the generators and its rays the facets). No rank test is needed.
std::vector<int> MaximalRows(const RowSets& sets, int m, int first) {
  std::vector<int> kept;
  kept.reserve(m);
  const int W = sets.words;
  std::vector<int> counts(m);
  for (int i = 0; i < m; ++i) counts[i] = sets.Count(i);
  for (int i = first; i < m; ++i) {
    const std::uint64_t* a = sets.row(i);
    bool keep = counts[i] > 0;
    for (int j = 0; j < m && keep; ++j) {
      if (j == i || counts[j] < counts[i]) continue;
      const std::uint64_t* b = sets.row(j);
      bool subset = true;
      bool equal = true;
      if (W == 1) {  // the common case (≤ 64 rays), kept to one word
        subset = (a[0] & ~b[0]) == 0;
        equal = a[0] == b[0];
      }
      for (int w = 0; W > 1 && w < W && subset; ++w) {
        subset = (a[w] & ~b[w]) == 0;
        equal &= a[w] == b[w];
      }
      if (subset && (!equal || j < i)) keep = false;
    }
    if (keep) kept.push_back(i);
  }
  return kept;
}

// The generators as cone rows (1, (p − centre)/spread) and (0, r), unit-
// normalised when `normalise`: row j of the m × D row-major result.
std::vector<double> HomogenisedGenerators(const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays,
                                          const Eigen::VectorXd& centre, double spread, bool normalise) {
  const Eigen::Index n = points.cols();
  const Eigen::Index D = points.rows() + 1;
  std::vector<double> data(static_cast<std::size_t>(n + rays.cols()) * D);
  Eigen::Map<Eigen::MatrixXd> rows(data.data(), D, n + rays.cols());  // column j is cone row j
  rows.topLeftCorner(1, n).setOnes();
  rows.bottomLeftCorner(D - 1, n) = (points.colwise() - centre) / spread;
  rows.topRightCorner(1, rays.cols()).setZero();
  rows.bottomRightCorner(D - 1, rays.cols()) = rays;
  if (normalise) rows.colwise().normalize();
  return data;
}

// The inequalities A z ≤ b as cone rows: t ≥ 0 first, then (bᵢ/scale, −aᵢ),
// unit-normalised when `normalise`.
std::vector<double> HomogenisedInequalities(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double scale,
                                            bool normalise) {
  const Eigen::Index D = A.cols() + 1;
  std::vector<double> data(static_cast<std::size_t>(A.rows() + 1) * D);
  Eigen::Map<Eigen::MatrixXd> rows(data.data(), D, A.rows() + 1);
  rows.col(0) = Eigen::VectorXd::Unit(D, 0);
  rows.block(0, 1, 1, A.rows()) = b.transpose() / scale;
  rows.bottomRightCorner(D - 1, A.rows()) = -A.transpose();
  if (normalise) rows.rightCols(A.rows()).colwise().normalize();
  return data;
}

class DdBackend final : public ConversionBackend {
 public:
  explicit DdBackend(const DdOptions& options)
      : ConversionBackend(options.exact_only ? "dd_exact" : "dd", {.unbounded = true, .exact = options.exact_only}),
        options_(options) {}

 protected:
  CoreFacets DoFacets(const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays) const final {
    // The facets of conv(P) + cone(R) are the extreme rays y = (β, −a) of
    // { y : (1, p)ᵀy ≥ 0 ∀p, (0, r)ᵀy ≥ 0 ∀r }, i.e. β − aᵀp ≥ 0, −aᵀr ≥ 0.
    // The floating run centres and scales the points to O(1).
    const int k = static_cast<int>(points.rows());
    ConeProblem cone;
    cone.D = k + 1;
    cone.m = static_cast<int>(points.cols() + rays.cols());
    const Eigen::VectorXd centre = points.rowwise().mean();
    const double spread = DataScale(points.colwise() - centre);
    cone.rows = HomogenisedGenerators(points, rays, centre, spread, true);
    cone.exact_rows = [&points, &rays] {
      return HomogenisedGenerators(points, rays, Eigen::VectorXd::Zero(points.rows()), 1.0, false);
    };
    CoreFacets result;
    Eigen::MatrixXd Y;
    RowSets sets;
    const bool exact = Solve(cone, Y, sets, result);
    if (result.status != ConversionStatus::kOk) return result;
    // y = (β, −a): a z ≤ β, in the centred and scaled frame when !exact.
    std::vector<Eigen::Index> kept;
    for (Eigen::Index r = 0; r < Y.cols(); ++r) {
      if (Y.col(r).tail(k).norm() > kRelativeRankTolerance * Y.col(r).cwiseAbs().maxCoeff()) kept.push_back(r);
    }
    result.A = -Y(Eigen::seqN(1, k), kept).transpose();
    result.b = Y(0, kept).transpose();
    if (!exact) result.b = spread * result.b + result.A * centre;
    // Extreme generators and incidence from the zero sets. A line direction
    // (±r both given) is on every cone ray and would dominate every point:
    // then the set is not pointed, and the base class canonicalises by rank.
    const int n = static_cast<int>(points.cols());
    for (int g = n; g < cone.m; ++g) {
      if (sets.Count(g) == Y.cols()) return result;
    }
    internal::CanonicalForm form;
    const std::vector<int> generators = MaximalRows(sets, cone.m, 0);
    for (const int g : generators) (g < n ? form.vertex_columns : form.ray_columns).push_back(g < n ? g : g - n);
    form.facet_rows.resize(kept.size());
    form.incidence.facet_vertices.resize(kept.size());
    form.incidence.facet_rays.resize(kept.size());
    for (std::size_t f = 0; f < kept.size(); ++f) {
      form.facet_rows[f] = static_cast<int>(f);
      int vertex = 0;
      int ray = 0;
      for (const int g : generators) {
        const bool on = sets.Has(g, static_cast<int>(kept[f]));
        if (g < n) {
          if (on) form.incidence.facet_vertices[f].push_back(vertex);
          ++vertex;
        } else {
          if (on) form.incidence.facet_rays[f].push_back(ray);
          ++ray;
        }
      }
    }
    result.form = std::make_unique<internal::CanonicalForm>(std::move(form));
    return result;
  }

  CoreGenerators DoGenerators(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) const final {
    // The generators of { A z ≤ b } are the extreme rays y = (t, z) of
    // { y : t ≥ 0, b t − A z ≥ 0 }: points z/t where t > 0, rays where t = 0.
    // The floating run scales b to O(1).
    const int k = static_cast<int>(A.cols());
    ConeProblem cone;
    cone.D = k + 1;
    cone.m = static_cast<int>(A.rows()) + 1;
    const double scale = DataScale(b);
    cone.rows = HomogenisedInequalities(A, b, scale, true);
    cone.exact_rows = [&A, &b] { return HomogenisedInequalities(A, b, 1.0, false); };
    CoreGenerators result;
    Eigen::MatrixXd Y;
    RowSets sets;
    const bool exact = Solve(cone, Y, sets, result);
    if (result.status != ConversionStatus::kOk) return result;
    const double t_zero = exact ? 0.0 : DdArithmetic<double>{}.zero_tol;
    std::vector<Eigen::Index> points;
    std::vector<Eigen::Index> rays;
    points.reserve(Y.cols());
    rays.reserve(Y.cols());
    for (Eigen::Index r = 0; r < Y.cols(); ++r) (Y(0, r) > t_zero ? points : rays).push_back(r);
    if (points.empty()) {
      result.status = ConversionStatus::kEmpty;
      return result;
    }
    result.points.resize(k, static_cast<Eigen::Index>(points.size()));
    for (std::size_t j = 0; j < points.size(); ++j) {
      result.points.col(j) = Y.col(points[j]).tail(k) / Y(0, points[j]) * (exact ? 1.0 : scale);
    }
    result.rays = Y(Eigen::seqN(1, k), rays);
    // Facets (never the row t ≥ 0, which is compared but not output) and
    // incidence from the zero sets.
    internal::CanonicalForm form;
    std::vector<int> generator_index(Y.cols());
    for (std::size_t j = 0; j < points.size(); ++j) generator_index[points[j]] = static_cast<int>(j);
    for (std::size_t j = 0; j < rays.size(); ++j) generator_index[rays[j]] = static_cast<int>(j);
    form.vertex_columns.resize(points.size());
    form.ray_columns.resize(rays.size());
    std::iota(form.vertex_columns.begin(), form.vertex_columns.end(), 0);
    std::iota(form.ray_columns.begin(), form.ray_columns.end(), 0);
    for (int row = 1; row < cone.m; ++row) {
      if (sets.Count(row) == static_cast<int>(Y.cols())) return result;  // an implicit equality: no form
    }
    const std::vector<int> facets = MaximalRows(sets, cone.m, 1);
    form.incidence.facet_vertices.reserve(facets.size());
    form.incidence.facet_rays.reserve(facets.size());
    form.facet_rows.reserve(facets.size());
    for (const int row : facets) {
      form.facet_rows.push_back(row - 1);
      std::vector<int>& on_points = form.incidence.facet_vertices.emplace_back();
      std::vector<int>& on_rays = form.incidence.facet_rays.emplace_back();
      on_points.reserve(sets.Count(row));
      for (const Eigen::Index p : points) {
        if (sets.Has(row, static_cast<int>(p))) on_points.push_back(generator_index[p]);
      }
      for (const Eigen::Index r : rays) {
        if (sets.Has(row, static_cast<int>(r))) on_rays.push_back(generator_index[r]);
      }
    }
    result.form = std::make_unique<internal::CanonicalForm>(std::move(form));
    return result;
  }

 private:
  // Runs the DD (floating, verified, with the exact fallback) and returns the
  // extreme rays as columns of Y; true when they came from the exact run.
  bool Solve(const ConeProblem& cone, Eigen::MatrixXd& Y, RowSets& sets, CoreOutcome& result) const {
    if (!options_.exact_only) {
      const DdOutput<double>& out = RunCone<double>(
          cone.rows, cone.m, cone.D, DdArithmetic<double>{.zero_tol = options_.zero_tolerance}, options_.work_budget);
      const std::string problem = out.ok ? VerifyFloating(cone, out) : out.message;
      if (out.over_budget) {
        // The exact run would cost more still.
        result.status = ConversionStatus::kNumericalFailure;
        result.message = "floating-point DD: " + problem;
        return false;
      }
      if (problem.empty()) {
        Y = Eigen::Map<const Eigen::MatrixXd>(out.rays.data(), cone.D, out.num_rays());
        sets = RaySetsOfRows(out, cone.m);
        return false;
      }
      result.exact_fallback = true;
      result.message = "floating-point DD: " + problem + "; re-ran in exact arithmetic";
    }
    const DdOutput<mpq_class>& out = RunCone<mpq_class>(RationaliseRows(cone.exact_rows(), cone.m, cone.D), cone.m,
                                                        cone.D, {}, options_.work_budget / kExactOperationCost);
    if (!out.ok) {
      result.status = ConversionStatus::kNumericalFailure;
      result.message += (result.message.empty() ? "" : "; ") + std::string("exact DD: ") + out.message;
      return true;
    }
    sets = RaySetsOfRows(out, cone.m);
    Y.resize(cone.D, out.num_rays());
    for (int r = 0; r < out.num_rays(); ++r) {
      for (int k = 0; k < cone.D; ++k) Y(k, r) = out.rays[static_cast<std::size_t>(r) * cone.D + k].get_d();
    }
    return true;
  }

  DdOptions options_;
};

}  // namespace

std::unique_ptr<ConversionBackend> MakeDdBackend(const DdOptions& options) {
  return std::make_unique<DdBackend>(options);
}

}  // namespace actpoly::internal
