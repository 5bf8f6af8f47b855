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

/** What the exact unit rows' least singular value may fall below the one
 * of their doubles' Gram–Schmidt factor: the rows' rounding (each entry to
 * 2⁻⁵², so some 1e-15 in all) and the factors' errors, generously. */
constexpr double kRowsRounding = 1e-14;
/** A double-double dot product's error relative to the vectors' lengths
 * (some units of 2⁻¹⁰⁶ per term), generously. */
constexpr double kDotRounding = 0x1p-98;
/** The double-double normal is corrected until its angle to the exact one
 * is below this, or for this many steps (each squares the relative error,
 * from ε over the rows' conditioning). */
constexpr double kEnough = 1e-28;
constexpr int kSteps = 3;

/** A floating normal with an error below this is exact enough to find a
 * known normal by (KnownNormals rounds directions to 2⁻²⁰)... */
constexpr double kFindable = 1e-8;
/** ... and one within this (the rows' conditioning 1e-4 or more: its
 * true error some units of ε over that) is kept as the normal's direction;
 * a less accurate one is remade in double-double. */
constexpr double kAccurate = 1024 * 0x1p-52 / 1e-4;

/** A double-double normal within this of the exact one is kept as the
 * normal's direction; a less accurate one is made exact. */
constexpr double kAccurateRefined = 1e-15;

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
  // The unit rows in doubles and their Gram–Schmidt factors (twice): a
  // lower bound on the exact unit rows' least singular value (theirs less
  // the rows' rounding), and the corrections of the null vector.
  Eigen::Matrix<double, 6, 5> Q;
  Eigen::Matrix<double, 5, 5> R = Eigen::Matrix<double, 5, 5>::Zero();
  std::array<double, 5> scale;  // 1 / |row|
  for (int k = 0; k < 5; ++k) {
    Eigen::Matrix<double, 6, 1> w;
    for (int e = 0; e < 6; ++e) w[e] = (*approx_[k])[e].hi;
    scale[k] = 1.0 / w.norm();
    w *= scale[k];
    for (int pass = 0; pass < 2; ++pass) {
      for (int p = 0; p < k; ++p) {
        const double c = Q.col(p).dot(w);
        R(p, k) += c;
        w -= c * Q.col(p);
      }
    }
    R(k, k) = w.norm();
    if (!(R(k, k) > kRowsRounding)) return;  // nothing proved
    Q.col(k) = w / R(k, k);
  }
  least_ = LeastSingularValueBound(R) - kRowsRounding;
  if (!(least_ > 0.0)) return;
  // The floating null vector (from the axis the rows leave most of), then
  // corrected by the residuals A n (in double-double) mapped back through
  // the factors, −Q R⁻ᵀ (A n), until they are as small as double-double
  // makes them. The residual bounds the angle to the exact null vector:
  // sin θ ≤ |A n| / (σ_min |n|).
  Eigen::Index axis = 0;
  Q.rowwise().squaredNorm().minCoeff(&axis);
  Eigen::Matrix<double, 6, 1> start = Eigen::Matrix<double, 6, 1>::Unit(axis);
  for (int pass = 0; pass < 2; ++pass) start -= Q * (Q.transpose() * start);
  start.normalize();
  for (int k = 0; k < 6; ++k) n_[k] = {start[k], 0.0};
  for (int step = 0;; ++step) {
    Eigen::Matrix<double, 5, 1> residual;
    for (int k = 0; k < 5; ++k) residual[k] = (Dot(*approx_[k], n_) * DoubleDouble{scale[k], 0.0}).hi;
    length_ = Length(n_);
    error_ = (residual.norm() + kDotRounding) / (least_ * length_);
    if (error_ < kEnough || step == kSteps) break;
    // R⁻ᵀ by forward substitution (Rᵀ is lower triangular).
    Eigen::Matrix<double, 5, 1> z;
    for (int k = 0; k < 5; ++k) {
      double t = -residual[k];
      for (int p = 0; p < k; ++p) t -= R(p, k) * z[p];
      z[k] = t / R(k, k);
    }
    const Eigen::Matrix<double, 6, 1> correction = Q * z;
    for (int k = 0; k < 6; ++k) n_[k] = n_[k] + DoubleDouble{correction[k], 0.0};
  }
  if (floating_.error < 1.0 && Approximate().dot(floating_.unit) < 0.0) {
    for (DoubleDouble& x : n_) x = -x;
  }
}

int FilteredNormal::OrientationOf(const Eigen::Matrix<double, 6, 1>& unit) const {
  // The floating direction where it decides (error below 1: the
  // directions' cosine is then far from 0), else the double-double one.
  if (floating_.error < 1.0) return unit.dot(floating_.unit) < 0.0 ? -1 : 1;
  if (refined_ && error_ < 0.5) return unit.dot(Approximate()) < 0.0 ? -1 : 1;
  return 1;
}

bool FilteredNormal::Refined() {
  Refine();
  return least_ > 0.0;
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
    const double bound = margin_ * (error_ + kDotRounding) * length_ * Length(approx);
    if (value > bound) return 1;
    if (value < -bound) return -1;
  }
  Exact();
  return orientation_ * SignOfDot(*exact_, w);
}

Eigen::Matrix<double, 6, 1> FilteredNormal::Unit() {
  if (exact_) return orientation_ * UnitDirection(*exact_);
  if (floating_.error < kAccurate) return floating_.unit;
  if (Refined() && error_ < kAccurateRefined) return Approximate();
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
    if (refined_ && error_ < kFindable) {
      exact_ = known_.Find(Approximate(), error_, rows_);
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
