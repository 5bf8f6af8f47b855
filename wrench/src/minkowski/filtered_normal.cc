#include "filtered_normal.h"

#include <algorithm>
#include <cmath>

#include "actpoly/geometry/demand.h"

namespace actpoly::internal::minkowski {
namespace {

// Double-double arithmetic (Dekker; Knuth's two-sum; the product's error
// by fused multiply-add): each operation's error is a few units of 2⁻¹⁰⁶.

DoubleDouble TwoSum(double a, double b) {
  const double s = a + b, v = s - a;
  return {s, (a - (s - v)) + (b - v)};
}

DoubleDouble QuickTwoSum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

DoubleDouble operator+(DoubleDouble x, DoubleDouble y) {
  DoubleDouble s = TwoSum(x.hi, y.hi);
  const DoubleDouble t = TwoSum(x.lo, y.lo);
  s.lo += t.hi;
  s = QuickTwoSum(s.hi, s.lo);
  s.lo += t.lo;
  return QuickTwoSum(s.hi, s.lo);
}

DoubleDouble operator-(DoubleDouble x) { return {-x.hi, -x.lo}; }

DoubleDouble operator*(DoubleDouble x, DoubleDouble y) {
  const double p = x.hi * y.hi;
  const double e = std::fma(x.hi, y.hi, -p) + (x.hi * y.lo + x.lo * y.hi);
  return QuickTwoSum(p, e);
}

DoubleDouble operator/(DoubleDouble x, DoubleDouble y) {
  const double q1 = x.hi / y.hi;
  DoubleDouble r = x + -(DoubleDouble{q1, 0.0} * y);
  const double q2 = r.hi / y.hi;
  r = r + -(DoubleDouble{q2, 0.0} * y);
  const double q3 = r.hi / y.hi;
  return QuickTwoSum(q1, q2) + DoubleDouble{q3, 0.0};
}

DoubleDouble Dot(const DoubleDouble6& a, const DoubleDouble6& b) {
  DoubleDouble sum;
  for (int k = 0; k < 6; ++k) sum = sum + a[k] * b[k];
  return sum;
}

double Length(const DoubleDouble6& a) {
  double sum = 0.0;
  for (const DoubleDouble& x : a) sum += x.hi * x.hi;
  return std::sqrt(sum);
}

/** a −= f b. */
void Subtract(DoubleDouble6& a, DoubleDouble f, const DoubleDouble6& b) {
  for (int k = 0; k < 6; ++k) a[k] = a[k] + -(f * b[k]);
}

/** What a double-double decision's error may be, relative to |n| |w| over
 * the rows' conditioning: generous against the few units of 2⁻¹⁰⁶ each
 * of some hundred operations makes. */
constexpr double kRelativeError = 0x1p-96;

/** Below this conditioning the double-double normal decides nothing. */
constexpr double kLeastConditioning = 1e-24;

}  // namespace

double LeastSingularValueBound(const Eigen::Matrix<double, 5, 5>& R) {
  // R⁻¹ column by column, by back substitution (R is upper triangular).
  double sum = 0.0;
  for (int c = 0; c < 5; ++c) {
    std::array<double, 5> x{};
    for (int r = c; r >= 0; --r) {
      double t = r == c ? 1.0 : 0.0;
      for (int k = r + 1; k <= c; ++k) t -= R(r, k) * x[k];
      x[r] = t / R(r, r);
      sum += x[r] * x[r];
    }
  }
  return 1.0 / std::sqrt(sum);
}

DoubleDouble6 ToDoubleDouble(const Integer6& v) {
  long bits = 0;
  for (const mpz_class& x : v) bits = std::max(bits, static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)));
  DoubleDouble6 out;
  mpz_class t, rest;
  for (int k = 0; k < 6; ++k) {
    if (sgn(v[k]) == 0) continue;
    // x = t 2^shift + rest, t its leading 106 bits; then t = hi + lo
    // exactly (hi truncated to 53 bits), each scaled by 2^(shift − bits).
    const long size = static_cast<long>(mpz_sizeinbase(v[k].get_mpz_t(), 2));
    const long shift = std::max(size - 106, 0L);
    mpz_tdiv_q_2exp(t.get_mpz_t(), v[k].get_mpz_t(), static_cast<mp_bitcnt_t>(shift));
    const double hi = t.get_d();
    rest = t - mpz_class(hi);
    const int scale = static_cast<int>(shift - bits);
    out[k] = QuickTwoSum(std::ldexp(hi, scale), std::ldexp(rest.get_d(), scale));
  }
  return out;
}

FilteredNormal::FilteredNormal(const std::array<const Integer6*, 5>& rows,
                               const std::array<const DoubleDouble6*, 5>& approx, KnownNormals& known, double margin)
    : rows_(rows), known_(known), margin_(margin) {
  // Gram–Schmidt twice, without square roots; R (in double) the unit
  // rows' triangular factor, from the first pass's coefficients.
  std::array<DoubleDouble6, 5> basis;
  std::array<DoubleDouble, 5> inverse;  // 1 / |basis[p]|²
  std::array<double, 5> norms;          // |basis[p]|
  Eigen::Matrix<double, 5, 5> R = Eigen::Matrix<double, 5, 5>::Zero();
  for (int k = 0; k < 5; ++k) {
    DoubleDouble6 q = *approx[k];
    const double length = Length(q);
    for (int pass = 0; pass < 2; ++pass) {
      for (int p = 0; p < k; ++p) {
        const DoubleDouble c = Dot(basis[p], q) * inverse[p];
        if (pass == 0) R(p, k) = c.hi * norms[p] / length;
        Subtract(q, c, basis[p]);
      }
    }
    R(k, k) = Length(q) / length;
    basis[k] = q;
    const DoubleDouble square = Dot(q, q);
    inverse[k] = DoubleDouble{1.0, 0.0} / square;
    norms[k] = std::sqrt(square.hi);
    if (!(R(k, k) > kLeastConditioning)) return;  // conditioning_ stays 0
  }
  conditioning_ = LeastSingularValueBound(R);
  if (!(conditioning_ > kLeastConditioning)) return;
  // n from the axis the rows leave most of.
  int axis = 0;
  double least = INFINITY;
  for (int a = 0; a < 6; ++a) {
    double in_span = 0.0;
    for (int p = 0; p < 5; ++p) in_span += basis[p][a].hi * basis[p][a].hi * inverse[p].hi;
    if (in_span < least) least = in_span, axis = a;
  }
  n_[axis] = {1.0, 0.0};
  for (int pass = 0; pass < 2; ++pass) {
    for (int p = 0; p < 5; ++p) Subtract(n_, Dot(basis[p], n_) * inverse[p], basis[p]);
  }
  length_ = Length(n_);
}

bool FilteredNormal::Independent() {
  if (conditioning_ > kLeastConditioning) return true;
  Exact();
  return rank_ == 5;
}

int FilteredNormal::Sign(const Integer6& w, const DoubleDouble6& approx) {
  if (conditioning_ > kLeastConditioning) {
    const double value = Dot(n_, approx).hi;
    const double bound = margin_ * kRelativeError * length_ * Length(approx) / conditioning_;
    if (value > bound) return 1;
    if (value < -bound) return -1;
  }
  Exact();
  return orientation_ * SignOfDot(*exact_, w);
}

Eigen::Matrix<double, 6, 1> FilteredNormal::Unit() {
  if (!(conditioning_ > kLeastConditioning)) Exact();
  if (exact_) return orientation_ * UnitDirection(*exact_);
  return Approximate();
}

Eigen::Matrix<double, 6, 1> FilteredNormal::Approximate() const {
  Eigen::Matrix<double, 6, 1> out;
  for (int k = 0; k < 6; ++k) out[k] = n_[k].hi;
  return out.normalized();
}

void FilteredNormal::Exact() {
  if (rank_ >= 0) return;
  if (conditioning_ > kLeastConditioning) {
    // Independent rows: a known normal orthogonal to them is theirs.
    const Eigen::Matrix<double, 6, 1> unit = Approximate();
    exact_ = known_.Find(unit, rows_);
    if (!exact_) {
      Integer6 n;
      ACTPOLY_DEMAND(IntegerNullVector({*rows_[0], *rows_[1], *rows_[2], *rows_[3], *rows_[4]}, &n) == 5);
      exact_ = &known_.Insert(std::move(n), unit);
    }
    rank_ = 5;
    // Oriented as the double-double normal, whose decisions stand.
    orientation_ = UnitDirection(*exact_).dot(unit) < 0.0 ? -1 : 1;
    return;
  }
  Integer6 n;
  rank_ = IntegerNullVector({*rows_[0], *rows_[1], *rows_[2], *rows_[3], *rows_[4]}, &n);
  if (rank_ == 5) {
    const Eigen::Matrix<double, 6, 1> unit = UnitDirection(n);
    exact_ = &known_.Insert(std::move(n), unit);
  }
}

}  // namespace actpoly::internal::minkowski
