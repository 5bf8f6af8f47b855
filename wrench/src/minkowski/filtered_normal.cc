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

/** A floating normal with an error below this is exact enough to find a
 * known normal by (KnownNormals rounds directions to 2⁻²⁰)... */
constexpr double kFindable = 1e-8;
/** ... and one within this (the rows' conditioning 1e-4 or more: its
 * true error some units of ε over that) is kept as the normal's direction;
 * a less accurate one is remade in double-double. */
constexpr double kAccurate = 1024 * 0x1p-52 / 1e-4;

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
                               const std::array<const DoubleDouble6*, 5>& approx, const FloatNormal& floating,
                               KnownNormals& known, double margin)
    : rows_(rows), approx_(approx), floating_(floating), known_(known), margin_(margin) {
  floating_.error *= margin;
}

void FilteredNormal::Refine() {
  if (refined_) return;
  refined_ = true;
  // Gram–Schmidt twice, without square roots; R (in double) the unit
  // rows' triangular factor, from the first pass's coefficients.
  std::array<DoubleDouble6, 5> basis;
  std::array<DoubleDouble, 5> inverse;  // 1 / |basis[p]|²
  std::array<double, 5> norms;          // |basis[p]|
  Eigen::Matrix<double, 5, 5> R = Eigen::Matrix<double, 5, 5>::Zero();
  for (int k = 0; k < 5; ++k) {
    DoubleDouble6 q = *approx_[k];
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
  if (floating_.error < 1.0 && Approximate().dot(floating_.unit) < 0.0) {
    for (DoubleDouble& x : n_) x = -x;
  }
}

int FilteredNormal::OrientationOf(const Eigen::Matrix<double, 6, 1>& unit) const {
  // The floating direction where it decides (error below 1: the
  // directions' cosine is then far from 0), else the double-double one.
  if (floating_.error < 1.0) return unit.dot(floating_.unit) < 0.0 ? -1 : 1;
  if (refined_ && conditioning_ > kLeastConditioning) return unit.dot(Approximate()) < 0.0 ? -1 : 1;
  return 1;
}

bool FilteredNormal::Refined() {
  Refine();
  return conditioning_ > kLeastConditioning;
}

bool FilteredNormal::Independent() {
  if (floating_.independent || Refined()) return true;
  Exact();
  return rank_ == 5;
}

int FilteredNormal::Sign(const Integer6& w, const DoubleDouble6& approx) {
  if (floating_.error < 1.0) {
    double value = 0.0;
    for (int k = 0; k < 6; ++k) value += floating_.unit[k] * approx[k].hi;
    const double bound = floating_.error * Length(approx);
    if (value > bound) return 1;
    if (value < -bound) return -1;
    // A tie of the data (the common case here) needs the integers: a
    // normal known already spares the double-double one.
    if (!looked_up_ && floating_.independent && floating_.lookup_error < kFindable) {
      looked_up_ = true;
      exact_ = known_.Find(floating_.lookup, floating_.lookup_error, rows_);
      if (exact_) rank_ = 5, orientation_ = OrientationOf(UnitDirection(*exact_));
    }
  }
  if (!exact_ && Refined()) {
    const double value = Dot(n_, approx).hi;
    const double bound = margin_ * kRelativeError * length_ * Length(approx) / conditioning_;
    if (value > bound) return 1;
    if (value < -bound) return -1;
  }
  Exact();
  return orientation_ * SignOfDot(*exact_, w);
}

Eigen::Matrix<double, 6, 1> FilteredNormal::Unit() {
  if (exact_) return orientation_ * UnitDirection(*exact_);
  if (floating_.error < kAccurate) return floating_.unit;
  if (Refined()) return Approximate();
  Exact();
  return orientation_ * UnitDirection(*exact_);
}

Eigen::Matrix<double, 6, 1> FilteredNormal::Approximate() const {
  Eigen::Matrix<double, 6, 1> out;
  for (int k = 0; k < 6; ++k) out[k] = n_[k].hi;
  return out.normalized();
}

void FilteredNormal::Exact() {
  if (rank_ >= 0) return;
  if (floating_.independent || Refined()) {
    // Independent rows: a known normal orthogonal to them is theirs.
    if (refined_ && conditioning_ > kLeastConditioning) {
      exact_ = known_.Find(Approximate(), 0.0, rows_);
    } else if (!looked_up_) {
      exact_ = known_.Find(floating_.lookup, floating_.lookup_error, rows_);
    }
    if (!exact_) {
      Integer6 n;
      ACTPOLY_DEMAND(IntegerNullVector({*rows_[0], *rows_[1], *rows_[2], *rows_[3], *rows_[4]}, &n) == 5);
      exact_ = &known_.Insert(std::move(n));
    }
    rank_ = 5;
    orientation_ = OrientationOf(UnitDirection(*exact_));
    return;
  }
  Integer6 n;
  rank_ = IntegerNullVector({*rows_[0], *rows_[1], *rows_[2], *rows_[3], *rows_[4]}, &n);
  if (rank_ == 5) exact_ = &known_.Insert(std::move(n));
}

}  // namespace actpoly::internal::minkowski
