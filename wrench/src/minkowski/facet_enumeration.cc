#include "facet_enumeration.h"

#include <gmpxx.h>

#include <Eigen/SVD>
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "actpoly/geometry/demand.h"
#include "exact_rows.h"

namespace actpoly::internal::minkowski {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
/** A row adding less than this fraction of its length to the rows before
 * it is checked for exact dependence on them (which ends the choice)... */
constexpr double kIllConditioned = 1e-6;
/** ... unless the unit rows' conditioning (a lower bound on their least
 * singular value, which the rows' rounding and Gram–Schmidt's errors move
 * by some units of ε, and a facet's fixed normal by its error) proves them
 * independent. */
constexpr double kIndependent = 1e-10;

/** The points G x_v as integer vectors M_v over positive denominators d_v
 * (G scaled by a power of two, x_v = N_v / d_v): G (x_b − x_a) is then a
 * positive multiple of d_a M_b − d_b M_a, made without a gcd. */
void LiftPoints(const Eigen::Matrix<double, 6, 3>& G, const std::vector<HomogeneousPoint>& x, std::vector<Integer6>& M,
                std::vector<mpz_class>& d) {
  std::array<mpq_class, 18> g;
  mpz_class scale = 1;
  for (int k = 0; k < 18; ++k) {
    g[k] = G(k % 6, k / 6);
    mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), g[k].get_den_mpz_t());
  }
  std::array<mpz_class, 18> Gi;
  for (int k = 0; k < 18; ++k) Gi[k] = g[k].get_num() * (scale / g[k].get_den());
  M.assign(x.size(), {});
  d.assign(x.size(), 1);
  for (size_t v = 0; v < x.size(); ++v) {
    d[v] = x[v].D;
    const std::array<mpz_class, 3>& N = x[v].N;
    for (int q = 0; q < 6; ++q) M[v][q] = Gi[q] * N[0] + Gi[6 + q] * N[1] + Gi[12 + q] * N[2];
  }
}

/** A positive multiple of G (x_b − x_a): d_a M_b − d_b M_a. */
Integer6 LiftedDifference(const std::vector<Integer6>& M, const std::vector<mpz_class>& d, int a, int b) {
  Integer6 out;
  for (int q = 0; q < 6; ++q) {
    out[q] = d[a] * M[b][q];
    mpz_submul(out[q].get_mpz_t(), d[b].get_mpz_t(), M[a][q].get_mpz_t());
  }
  return out;
}

/** G (x_b − x_a), exactly, as the primitive positive integer multiple. */
Integer6 ExactRow(const std::vector<Integer6>& M, const std::vector<mpz_class>& d, int a, int b) {
  Integer6 out = LiftedDifference(M, d, a, b);
  mpz_class common = 0;
  for (const mpz_class& v : out) mpz_gcd(common.get_mpz_t(), common.get_mpz_t(), v.get_mpz_t());
  if (common > 1) {
    for (mpz_class& v : out) mpz_divexact(v.get_mpz_t(), v.get_mpz_t(), common.get_mpz_t());
  }
  return out;
}

/** Gram–Schmidt of the unit row r against Q's first k columns (twice):
 * the new column of Q and of the triangular factor R (r = Q R's column k),
 * and the residual's length. */
double AddColumn(Eigen::Matrix<double, 6, 6>& Q, Eigen::Matrix<double, 6, 6>& R, int k, const Vec6& r) {
  Vec6 w = r;
  R.col(k).setZero();
  for (int pass = 0; pass < 2; ++pass) {
    for (int p = 0; p < k; ++p) {
      const double c = Q.col(p).dot(w);
      R(p, k) += c;
      w -= c * Q.col(p);
    }
  }
  const double residual = w.norm();
  R(k, k) = residual;
  if (residual > 0.0) Q.col(k) = w / residual;
  return residual;
}

}  // namespace

void FacetEnumeration::Reset(const std::vector<Summand>& summands, const EnumerationLimits& limits) {
  limits_ = limits;
  parts_.clear();
  known_.Clear();
  facets_.clear();
  facet_index_.Clear();
  found_.clear();
  leaves_ = refined_leaves_ = exact_leaves_ = rank_checks_ = 0;
  message_.clear();
  for (const Summand& summand : summands) {
    Part& part = parts_.emplace_back();
    part.G = summand.G;
    part.faces = ExactSummandFaces(summand.A, summand.b);
    const Eigen::Matrix3Xd& points = part.faces.points;
    if (points.cols() == 0) continue;
    // What the floating values y·(x_v − x_t) are rounded against: the
    // points' spread and their distance from the origin.
    const Eigen::Vector3d centre = points.rowwise().mean();
    for (Eigen::Index v = 0; v < points.cols(); ++v) {
      part.extent =
          std::max(part.extent, (summand.G * (points.col(v) - centre)).norm() + (summand.G * points.col(v)).norm());
    }
    part.options.push_back({});
    part.differences.resize(points.cols());
    LiftPoints(summand.G, part.faces.exact, part.lifted, part.denominators);
    for (const ExactFace& face : part.faces.faces) {
      Option option{face.points, face.dim, face.span, {}, {}, {}};
      for (int q = 1; q <= face.dim; ++q) {
        // The floating row is the exact one rounded, not a difference of
        // rounded points (which a short edge would turn far).
        option.exact_rows[q - 1] = ExactRow(part.lifted, part.denominators, face.span[0], face.span[q]);
        option.approx_rows[q - 1] = ToDoubleDouble(option.exact_rows[q - 1]);
        option.rows[q - 1] = UnitDirection(option.exact_rows[q - 1]);
      }
      part.options.push_back(option);
    }
    part.covering.assign(part.options.size(), {});
    part.vertex_covering.assign(points.cols(), {});
    for (int o = 1; o < static_cast<int>(part.options.size()); ++o) {
      const Option& above = part.options[o];
      for (int a = 1; a < static_cast<int>(part.options.size()); ++a) {
        const Option& face = part.options[a];
        if (face.dim + 1 == above.dim && (above.points & face.points) == face.points) part.covering[a].push_back(o);
      }
      if (above.dim == 1) {
        for (Mask m = above.points; m; m &= m - 1) part.vertex_covering[std::countr_zero(m)].push_back(o);
      }
    }
  }
  for (size_t i = 0; i < parts_.size(); ++i) within_[i] = parts_[i].faces.all;
  room_.assign(parts_.size() + 1, 0);
  for (int i = static_cast<int>(parts_.size()) - 1; i >= 0; --i) room_[i] = room_[i + 1] + parts_[i].faces.full * 3;
}

double FacetEnumeration::CountLeaves() const {
  // ways[r]: choices for the summands so far with r rows.
  std::array<double, 6> ways{1, 0, 0, 0, 0, 0};
  for (const Part& part : parts_) {
    std::array<double, 6> next{};
    for (int r = 0; r <= 5; ++r) {
      for (const Option& option : part.options) {
        if (r + option.dim <= 5) next[r + option.dim] += ways[r];
      }
    }
    ways = next;
  }
  return ways[5];
}

bool FacetEnumeration::Check() {
  Eigen::MatrixXd directions(6, 0);
  for (size_t i = 0; i < parts_.size(); ++i) {
    const Part& part = parts_[i];
    if (!part.faces.full) {
      return Fail("summand " + std::to_string(i) +
                  " is not a bounded polytope of dimension three with at most 64 "
                  "vertices and rows");
    }
    const Eigen::MatrixXd D = part.G * (part.faces.points.colwise() - part.faces.points.col(0));
    directions.conservativeResize(6, directions.cols() + D.cols());
    directions.rightCols(D.cols()) = D;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(directions);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (sigma.size() < 6 || !(sigma[5] > 1e-9 * sigma[0])) return Fail("the sum is not of full dimension");
  return true;
}

bool FacetEnumeration::Run(std::size_t goal) {
  if (!Check()) return false;
  const double count = CountLeaves();
  if (goal == 0 && count > limits_.max_leaves) {
    return Fail("the summands' faces make " + std::to_string(static_cast<long long>(count)) +
                " combinations, over the enumeration's " + std::to_string(static_cast<long long>(limits_.max_leaves)));
  }
  goal_ = goal;
  const bool done = Descend(0, 0);
  goal_ = 0;
  return done;
}

int FacetEnumeration::OptionOf(int i, Mask m) const {
  if (std::has_single_bit(m)) return 0;
  const std::vector<Option>& options = parts_[i].options;
  for (int o = 1; o < static_cast<int>(options.size()); ++o) {
    if (options[o].points == m) return o;
  }
  return -1;
}

bool FacetEnumeration::Descend(int i, int rows) {
  if (i == static_cast<int>(parts_.size())) return rows == 5 ? Leaf() : true;
  const std::vector<Option>& options = parts_[i].options;
  for (int o = 0; o < static_cast<int>(options.size()); ++o) {
    const int total = rows + options[o].dim;
    if (total > 5 || total + room_[i + 1] < 5 || (options[o].points & ~within_[i]) != 0) continue;
    chosen_[i] = o;
    const bool independent = AddRows(i, rows);
    if (!message_.empty()) return false;  // over a budget
    if (independent && !Descend(i + 1, total)) return false;
    if (goal_ > 0 && facets_.size() >= goal_) return true;
  }
  chosen_[i] = 0;
  return true;
}

bool FacetEnumeration::AddRows(int i, int rows) {
  const Option& option = parts_[i].options[chosen_[i]];
  for (int q = 0; q < option.dim; ++q) {
    const double residual = AddColumn(Q_, R_, rows + q, option.rows[q]);
    if (residual < kIllConditioned && Conditioning(rows + q + 1) < kIndependent && Dependent(i, q)) return false;
  }
  return true;
}

bool FacetEnumeration::Decide(const std::array<int, kMaxSummands>& options) {
  found_.clear();
  if (leaves_ >= limits_.max_leaves) {
    return Fail("over the budget of " + std::to_string(static_cast<long long>(limits_.max_leaves)) +
                " choices of faces");
  }
  int rows = 0;
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i) {
    chosen_[i] = options[i];
    if (!AddRows(i, rows)) return message_.empty();
    rows += parts_[i].options[options[i]].dim;
  }
  ACTPOLY_DEMAND(rows == 5);
  return Leaf();
}

double FacetEnumeration::Conditioning(int count) const {
  Eigen::Matrix<double, 5, 5> R = Eigen::Matrix<double, 5, 5>::Identity();
  R.topLeftCorner(count, count) = R_.topLeftCorner(count, count);
  return LeastSingularValueBound(R);
}

bool FacetEnumeration::Dependent(int i, int q) {
  if (++rank_checks_ > limits_.max_rank_checks) {
    Fail("over the budget of " + std::to_string(limits_.max_rank_checks) + " rows checked for dependence");
    return true;
  }
  std::vector<Integer6> rows;  // within a facet, all orthogonal to its normal: their rank is theirs
  for (int j = 0; j <= i; ++j) {
    const Option& option = parts_[j].options[chosen_[j]];
    for (int p = 0; p <= (j == i ? q : option.dim - 1); ++p) rows.push_back(option.exact_rows[p]);
  }
  return IntegerRank(rows) < static_cast<int>(rows.size());
}

bool FacetEnumeration::Leaf() {
  ++leaves_;
  // The normal: the unit vector orthogonal to the five rows, from the axis
  // they leave most of.
  Eigen::Index axis = 0;
  Q_.leftCols(5).rowwise().squaredNorm().minCoeff(&axis);
  Vec6 n = Vec6::Unit(axis);
  for (int pass = 0; pass < 2; ++pass) {
    for (int p = 0; p < 5; ++p) n -= Q_.col(p).dot(n) * Q_.col(p);
  }
  n.normalize();
  // The normal's error is ε over the unit rows' least singular value, which
  // a row's residual against those before it can far exceed.
  const double conditioning = Conditioning(5);
  const double bound = limits_.filter_margin * 1024 * kEpsilon / conditioning;
  // The sign: the first comparison that decides one; another that decides
  // the other rejects the choice. Undecided comparisons go to ExactLeaf.
  int sign = 0;
  bool undecided = false;
  const int count = static_cast<int>(parts_.size());
  std::array<Eigen::Vector3d, kMaxSummands> y;
  for (int i = 0; i < count; ++i) {
    const Part& part = parts_[i];
    y[i] = part.G.transpose() * n;
    const Option& option = part.options[chosen_[i]];
    if (option.dim == 0 || option.points == within_[i]) continue;
    const double tol = bound * part.extent;
    const double base = y[i].dot(part.faces.points.col(option.span[0]));
    for (Mask m = within_[i] & ~option.points; m; m &= m - 1) {
      const double value = y[i].dot(part.faces.points.col(std::countr_zero(m))) - base;
      const int wants = value > tol ? -1 : value < -tol ? 1 : 0;
      if (wants == 0) {
        undecided = true;
      } else if (sign == -wants) {
        return true;
      } else {
        sign = wants;
      }
    }
  }
  if (sign == 0 || undecided) return ExactLeaf(n, conditioning);
  FaceKey face;
  for (int i = 0; i < count; ++i) {
    const Part& part = parts_[i];
    const Option& option = part.options[chosen_[i]];
    if (option.dim > 0) {
      face.masks[i] = option.points;
      continue;
    }
    // A point: the summand's vertex at the normal, which must be alone.
    const double tol = bound * part.extent;
    int best = -1;
    double top = -std::numeric_limits<double>::infinity(), second = top;
    for (Mask m = within_[i]; m; m &= m - 1) {
      const double value = sign * y[i].dot(part.faces.points.col(std::countr_zero(m)));
      if (value > top) {
        second = top, top = value, best = std::countr_zero(m);
      } else {
        second = std::max(second, value);
      }
    }
    if (second >= top - tol) return ExactLeaf(n, conditioning);
    face.masks[i] = Mask{1} << best;
  }
  // The decisions stand; the normal, kept (and a facet's fixed row for its
  // ridges), is made as accurate as the data where the rows are close.
  const Vec6 unit = Within(ChoiceNormal(n, conditioning).Unit());
  Accept(face, sign * (unit.dot(n) < 0.0 ? Vec6(-unit) : unit));
  return true;
}

const std::vector<FacetEnumeration::Difference>& FacetEnumeration::Differences(int i, int t) {
  std::vector<Difference>& out = parts_[i].differences[t];
  if (!out.empty()) return out;
  const Part& part = parts_[i];
  for (size_t v = 0; v < part.faces.exact.size(); ++v) {
    Integer6 exact = LiftedDifference(part.lifted, part.denominators, t, static_cast<int>(v));
    const DoubleDouble6 approx = ToDoubleDouble(exact);
    out.push_back({std::move(exact), approx});
  }
  return out;
}

Vec6 FacetEnumeration::Within(const Vec6& unit) const {
  // Within a facet the exact null vector is that of the rows and a unit
  // row (ChoiceNormal): as a direction, the ridge's normal is its part in
  // the facet's hyperplane.
  return fixed_ ? Vec6((unit - unit.dot(Q_.col(0)) * Q_.col(0)).normalized()) : unit;
}

FilteredNormal FacetEnumeration::ChoiceNormal(const Vec6& n, double conditioning) {
  std::array<const Integer6*, 5> rows;
  std::array<const DoubleDouble6*, 5> approx;
  int r = 0;
  const double error = 1024 * kEpsilon / conditioning;
  FloatNormal floating{n, error, n, error, conditioning > kIndependent};
  if (fixed_) {
    // Within a facet (normal n_F), the points' differences and the rows
    // are orthogonal to n_F, and a functional on n_F⊥ vanishing on the four
    // rows is a multiple of the ridge's normal n's: the null vector of the
    // rows and a unit row e_a (n_F,a ≠ 0) is one, n_F,a n − n_a n_F, and far
    // smaller than with n_F as a row. Its direction has n_F's error too.
    rows[r] = &axis_row_, approx[r++] = &axis_approx_;
    const Vec6 normal = Q_.col(0);
    floating.lookup = (normal[axis_] * n - n[axis_] * normal).normalized();  // |·| ≥ |n_F,a| ≥ 1/√6
    floating.lookup_error = 8 * error + kKeptNormalError;
  }
  for (size_t i = 0; i < parts_.size(); ++i) {
    const Option& option = parts_[i].options[chosen_[i]];
    for (int q = 0; q < option.dim; ++q) rows[r] = &option.exact_rows[q], approx[r++] = &option.approx_rows[q];
  }
  return FilteredNormal(rows, approx, floating, known_, limits_.filter_margin);
}

bool FacetEnumeration::ExactLeaf(const Vec6& estimate, double conditioning) {
  if (ridges_ && InKnownRidge()) return true;
  ++refined_leaves_;
  FilteredNormal n = ChoiceNormal(estimate, conditioning);
  const bool decided = DecideExactly(n, estimate);
  if (n.used_integers() && ++exact_leaves_ > limits_.max_exact_leaves) {
    return Fail("over the budget of " + std::to_string(limits_.max_exact_leaves) +
                " choices decided in rational arithmetic");
  }
  return decided;
}

bool FacetEnumeration::DecideExactly(FilteredNormal& n, const Vec6& estimate) {
  if (!n.Independent()) return true;
  const int count = static_cast<int>(parts_.size());
  // The sign: the first point off a chosen face decides it.
  int sign = 0;
  for (int i = 0; i < count && sign == 0; ++i) {
    const Option& option = parts_[i].options[chosen_[i]];
    if (option.dim == 0 || option.points == within_[i]) continue;
    const std::vector<Difference>& W = Differences(i, option.span[0]);
    for (Mask m = within_[i] & ~option.points; m && sign == 0; m &= m - 1) {
      const Difference& w = W[std::countr_zero(m)];
      sign = -n.Sign(w.exact, w.approx);
    }
  }
  // No point off a chosen face: the chosen faces' summands lie whole on
  // both facets, n and −n.
  if (sign != 0) return ExactFacet(n, sign, estimate);
  return ExactFacet(n, 1, estimate) && ExactFacet(n, -1, estimate);
}

bool FacetEnumeration::ExactFacet(FilteredNormal& n, int sign, const Vec6& floating) {
  const Vec6 unit = Within(n.Unit());
  const Vec6 estimate = floating.dot(unit) < 0.0 ? Vec6(-floating) : floating;
  FaceKey face;
  for (int i = 0; i < static_cast<int>(parts_.size()); ++i) {
    const Part& part = parts_[i];
    const Option& option = part.options[chosen_[i]];
    if (option.dim > 0 && option.points == within_[i]) {
      face.masks[i] = within_[i];
      continue;
    }
    // The support face, from the chosen face's first point, or (a point
    // chosen) from the best point at the estimate, moved while a point is
    // better.
    int top = option.span[0];
    if (option.dim == 0) {
      const Eigen::RowVectorXd values = sign * estimate.transpose() * part.G * part.faces.points;
      top = std::countr_zero(within_[i]);
      for (Mask m = within_[i]; m; m &= m - 1) {
        if (values[std::countr_zero(m)] > values[top]) top = std::countr_zero(m);
      }
    }
    // A chosen face's points are on the hyperplane (its rows are on it).
    Mask on = 0;
    for (bool moved = true; moved;) {
      moved = false;
      on = option.dim > 0 ? option.points : Mask{1} << top;
      const std::vector<Difference>& W = Differences(i, top);
      for (Mask m = within_[i] & ~on; m; m &= m - 1) {
        const int v = std::countr_zero(m);
        const int side = sign * n.Sign(W[v].exact, W[v].approx);
        if (side > 0 && option.dim > 0) return true;  // the chosen face is not on the support face
        if (side > 0) {
          top = v, moved = true;
          break;
        }
        on |= static_cast<Mask>(side == 0) << v;
      }
    }
    face.masks[i] = on;
  }
  Accept(face, sign * unit);
  return true;
}

void FacetEnumeration::Accept(const FaceKey& face, const Vec6& normal) {
  std::vector<EnumeratedFacet>& out = ridges_ ? *ridges_ : facets_;
  InternTable<FaceKey, FaceKeyHash>& index = ridges_ ? ridge_index_ : facet_index_;
  const auto [number, inserted] = index.Insert(face);  // numbered as `out`
  if (!ridges_) found_.push_back(number);
  if (!inserted) return;
  EnumeratedFacet& facet = out.emplace_back();
  facet.face = face;
  facet.normal = normal;
  facet.choice = chosen_;
  int dims = 0;
  for (size_t i = 0; i < parts_.size(); ++i) {
    const Part& part = parts_[i];
    const int on = std::countr_zero(face.masks[i]);
    facet.value += normal.dot(part.G * part.faces.points.col(on));
    dims += part.faces.FaceDimension(face.masks[i]);
  }
  facet.product = dims == 5 - fixed_;
}

}  // namespace actpoly::internal::minkowski
