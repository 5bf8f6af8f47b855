#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "actpoly/geometry/tolerances.h"

/** @file
 * The double-description method (Motzkin; Fukuda & Prodon 1996) for the
 * extreme rays of a pointed polyhedral cone { y ∈ R^D : M y ≥ 0 }, templated
 * on the scalar (double, or mpq_class for exact arithmetic) and on the
 * dimension (a compile-time D for the fast paths, 0 for a run-time one).
 *
 * Techniques (docs/design.md §4): rays stored contiguously, zero sets as machine
 * words compared with popcount, the combinatorial adjacency test with the
 * D − 2 cardinality prefilter, rows inserted in index order after an initial
 * simplicial cone.
 */

namespace actpoly::internal {

/** Sign tests and ray normalisation for one scalar type. */
template <typename T>
struct DdArithmetic;

template <>
struct DdArithmetic<double> {
  /** |v| ≤ zero_tol counts as 0; rows are unit-normalised and rays
   * max-normalised, so values are O(1) and an absolute tolerance is relative. */
  double zero_tol = kRelativeIncidenceTolerance;

  int Sign(double v) const { return v > zero_tol ? 1 : (v < -zero_tol ? -1 : 0); }

  /** Divides r by its largest |entry|; false if r is (numerically) zero. */
  bool Normalise(double* r, int D) const {
    double largest = 0.0;
    for (int k = 0; k < D; ++k) largest = std::max(largest, std::abs(r[k]));
    if (!(largest > zero_tol)) return false;
    for (int k = 0; k < D; ++k) r[k] /= largest;
    return true;
  }
};

template <>
struct DdArithmetic<mpq_class> {
  int Sign(const mpq_class& v) const { return sgn(v); }

  /** Scales r to the primitive integer vector on its ray. */
  bool Normalise(mpq_class* r, int D) const {
    mpz_class denominators = 1;
    mpz_class numerators = 0;
    for (int k = 0; k < D; ++k) {
      if (sgn(r[k]) == 0) continue;
      denominators = lcm(denominators, r[k].get_den());
      numerators = gcd(numerators, r[k].get_num());
    }
    if (numerators == 0) return false;
    const mpq_class factor(denominators, numerators);
    for (int k = 0; k < D; ++k) r[k] *= factor;
    return true;
  }
};

/** The extreme rays of a cone and, per ray, the set of rows it makes tight. */
template <typename T>
struct DdOutput {
  bool ok = false;
  std::string message;                   ///< why it failed, when !ok
  bool over_budget = false;              ///< it failed because its work passed the budget
  int dimension = 0;                     ///< D
  int words = 0;                         ///< 64-bit words per zero set
  std::vector<T> rays;                   ///< num_rays() × D, row-major
  std::vector<std::uint64_t> zero_sets;  ///< num_rays() × words
  int num_rays() const { return dimension == 0 ? 0 : static_cast<int>(rays.size()) / dimension; }
};

/**
 * Extreme rays of the pointed cone { y : M y ≥ 0 }. M is m × D, row-major,
 * and must have rank D (the caller removes lineality first); otherwise the
 * output is !ok with a message. kD is D at compile time, or 0.
 */
template <typename T, int kD>
class DoubleDescription {
 public:
  explicit DoubleDescription(DdArithmetic<T> arithmetic = {}) : arithmetic_(arithmetic) {}

  void set_arithmetic(DdArithmetic<T> arithmetic) { arithmetic_ = arithmetic; }

  /** Runs the method. The output lives in this object (so that a reused
   * object does not allocate in steady state) until the next Run. The run
   * stops (!ok, with a message that says so) once its work passes `budget`
   * word operations (dot products, adjacency tests): a count, not a time,
   * so that whether a run finishes does not depend on the machine. */
  const DdOutput<T>& Run(const std::vector<T>& M, int m, int run_time_D,
                         std::uint64_t budget = std::numeric_limits<std::uint64_t>::max()) {
    budget_ = budget;
    work_ = 0;
    D_ = kD > 0 ? kD : run_time_D;
    m_ = m;
    words_ = (m + 63) / 64;
    out_.ok = false;
    out_.over_budget = false;
    out_.message.clear();
    out_.dimension = D_;
    out_.words = words_;
    out_.rays.clear();
    out_.zero_sets.clear();
    common_.resize(words_);
    basis_.clear();
    if (!InitialCone(M, out_.message)) return out_;
    in_basis_.assign(m, false);
    for (const int i : basis_) in_basis_[i] = true;
    for (int i = 0; i < m; ++i) {
      if (in_basis_[i]) continue;
      if (!AddRow(&M[static_cast<std::size_t>(i) * D_], i, out_.message)) return out_;
    }
    out_.ok = true;
    return out_;
  }

 private:
  int D() const { return kD > 0 ? kD : D_; }
  int num_rays() const { return static_cast<int>(out_.rays.size()) / D(); }
  T* ray(int r) { return &out_.rays[static_cast<std::size_t>(r) * D()]; }
  std::uint64_t* zero_set(int r) { return &out_.zero_sets[static_cast<std::size_t>(r) * words_]; }

  T Dot(const T* row, const T* y) const {
    T sum = row[0] * y[0];
    for (int k = 1; k < D(); ++k) sum += row[k] * y[k];
    return sum;
  }

  // Picks D independent rows (in index order) and starts from the simplicial
  // cone they bound: its rays are the columns of the inverse of those rows.
  bool InitialCone(const std::vector<T>& M, std::string& message) {
    using std::abs;
    const int n = D();
    std::vector<int>& basis = basis_;
    std::vector<T>& echelon = echelon_;  // reduced copies of the chosen rows
    std::vector<int>& pivots = pivots_;
    std::vector<T>& row = row_;
    echelon.clear();
    pivots.clear();
    row.resize(n);
    for (int i = 0; i < m_ && static_cast<int>(basis.size()) < n; ++i) {
      for (int k = 0; k < n; ++k) row[k] = M[static_cast<std::size_t>(i) * n + k];
      for (std::size_t e = 0; e < pivots.size(); ++e) {
        const T* reduced = &echelon[e * n];
        const T factor = row[pivots[e]] / reduced[pivots[e]];
        if (factor == 0) continue;
        for (int k = 0; k < n; ++k) row[k] -= factor * reduced[k];
      }
      int pivot = -1;
      T best = 0;
      for (int k = 0; k < n; ++k) {
        const T magnitude = abs(row[k]);
        if (arithmetic_.Sign(magnitude) > 0 && (pivot < 0 || magnitude > best)) {
          pivot = k;
          best = magnitude;
        }
      }
      if (pivot < 0) continue;
      echelon.insert(echelon.end(), row.begin(), row.end());
      pivots.push_back(pivot);
      basis.push_back(i);
    }
    if (static_cast<int>(basis.size()) < n) {
      message = "the constraint matrix has rank " + std::to_string(basis.size()) + " < " + std::to_string(n);
      return false;
    }
    // Gauss–Jordan on [B | I] gives B⁻¹; its column j is tight at every basis
    // row but the j-th.
    std::vector<T>& B = inverse_;
    B.assign(static_cast<std::size_t>(n) * 2 * n, T(0));
    for (int r = 0; r < n; ++r) {
      for (int k = 0; k < n; ++k) B[r * 2 * n + k] = M[static_cast<std::size_t>(basis[r]) * n + k];
      B[r * 2 * n + n + r] = 1;
    }
    for (int col = 0; col < n; ++col) {
      int pivot = col;
      for (int r = col + 1; r < n; ++r) {
        if (abs(B[r * 2 * n + col]) > abs(B[pivot * 2 * n + col])) pivot = r;
      }
      if (arithmetic_.Sign(B[pivot * 2 * n + col]) == 0) {
        message = "the initial basis is numerically singular";
        return false;
      }
      if (pivot != col) {
        for (int k = 0; k < 2 * n; ++k) std::swap(B[pivot * 2 * n + k], B[col * 2 * n + k]);
      }
      const T inverse = T(1) / B[col * 2 * n + col];
      for (int k = 0; k < 2 * n; ++k) B[col * 2 * n + k] *= inverse;
      for (int r = 0; r < n; ++r) {
        if (r == col) continue;
        const T factor = B[r * 2 * n + col];
        if (factor == 0) continue;
        for (int k = 0; k < 2 * n; ++k) B[r * 2 * n + k] -= factor * B[col * 2 * n + k];
      }
    }
    out_.rays.assign(static_cast<std::size_t>(n) * n, T(0));
    out_.zero_sets.assign(static_cast<std::size_t>(n) * words_, 0);
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) ray(j)[k] = B[k * 2 * n + n + j];
      if (!arithmetic_.Normalise(ray(j), n)) {
        message = "a ray of the initial cone vanished";
        return false;
      }
      for (int r = 0; r < n; ++r) {
        if (r != j) zero_set(j)[basis[r] / 64] |= std::uint64_t{1} << (basis[r] % 64);
      }
    }
    return true;
  }

  // Intersects the current cone with the half-space row · y ≥ 0.
  bool AddRow(const T* row, int index, std::string& message) {
    const int R = num_rays();
    if (static_cast<int>(values_.size()) < R) {  // grow only: steady state neither allocates nor clears
      values_.resize(R);
      signs_.resize(R);
      positive_.resize(R);
      negative_.resize(R);
    }
    int num_positive = 0;
    int num_negative = 0;
    for (int r = 0; r < R; ++r) {
      values_[r] = Dot(row, ray(r));
      const int sign = arithmetic_.Sign(values_[r]);
      signs_[r] = sign;
      if (sign > 0) positive_[num_positive++] = r;
      if (sign < 0) negative_[num_negative++] = r;
    }
    // The row's work, in word operations: its dot products, the adjacency
    // tests of its ray pairs (zero sets of `words_` words) and, for many
    // rays, the transposed zero sets they read.
    work_ += static_cast<std::uint64_t>(R) * static_cast<std::uint64_t>(D()) +
             static_cast<std::uint64_t>(num_positive) * static_cast<std::uint64_t>(num_negative) * words_ +
             (R > kScanRays ? static_cast<std::uint64_t>(m_) * static_cast<std::uint64_t>((R + 63) / 64) : 0);
    if (work_ > budget_) {
      message = "stopped at row " + std::to_string(index) + " of " + std::to_string(m_) + " with " + std::to_string(R) +
                " rays: over the work budget of " + std::to_string(budget_) + " word operations";
      out_.over_budget = true;
      return false;
    }
    const std::uint64_t bit = std::uint64_t{1} << (index % 64);
    const int word = index / 64;
    if (num_negative == 0) {
      for (int r = 0; r < R; ++r) {
        if (signs_[r] == 0) zero_set(r)[word] |= bit;
      }
      return true;
    }
    // The adjacent (positive, negative) pairs, each giving one new ray on the
    // hyperplane; the new rays go behind the current ones, which the
    // adjacency test alone reads.
    pairs_.clear();
    if (R > kScanRays) BuildRowRays(R);
    for (int a = 0; a < num_positive; ++a) {
      for (int b = 0; b < num_negative; ++b) {
        if (Adjacent(positive_[a], negative_[b], R)) pairs_.emplace_back(positive_[a], negative_[b]);
      }
    }
    const int total = R + static_cast<int>(pairs_.size());
    out_.rays.resize(static_cast<std::size_t>(total) * D());
    out_.zero_sets.resize(static_cast<std::size_t>(total) * words_);
    for (int e = 0; e < static_cast<int>(pairs_.size()); ++e) {
      const auto [p, n] = pairs_[e];
      // y = v_p · n − v_n · p  has row · y = 0 and lies between p and n.
      T* y = ray(R + e);
      const T& vp = values_[p];
      const T& vn = values_[n];
      for (int k = 0; k < D(); ++k) y[k] = vp * ray(n)[k] - vn * ray(p)[k];
      if (!arithmetic_.Normalise(y, D())) {
        message = "a new ray vanished while adding row " + std::to_string(index);
        return false;
      }
      std::uint64_t* zero = zero_set(R + e);
      const std::uint64_t* zp = zero_set(p);
      const std::uint64_t* zn = zero_set(n);
      for (int w = 0; w < words_; ++w) zero[w] = zp[w] & zn[w];
      zero[word] |= bit;
    }
    // Keep the rays with row · y ≥ 0 (and every new one), compacting in place.
    int kept = 0;
    for (int r = 0; r < total; ++r) {
      if (r < R && signs_[r] < 0) continue;
      if (r < R && signs_[r] == 0) zero_set(r)[word] |= bit;
      if (kept != r) {
        std::copy(ray(r), ray(r) + D(), ray(kept));
        std::copy(zero_set(r), zero_set(r) + words_, zero_set(kept));
      }
      ++kept;
    }
    out_.rays.resize(static_cast<std::size_t>(kept) * D());
    out_.zero_sets.resize(static_cast<std::size_t>(kept) * words_);
    return true;
  }

  // Row i's rays as a bitset over the current R rays (the transpose of their
  // zero sets), at row_rays_[i * ray_words_, (i + 1) * ray_words_).
  void BuildRowRays(int R) {
    ray_words_ = (R + 63) / 64;
    row_rays_.assign(static_cast<std::size_t>(m_) * ray_words_, 0);
    for (int r = 0; r < R; ++r) {
      const std::uint64_t* zero = zero_set(r);
      for (int w = 0; w < words_; ++w) {
        for (std::uint64_t bits = zero[w]; bits != 0; bits &= bits - 1) {
          const int i = 64 * w + std::countr_zero(bits);
          row_rays_[static_cast<std::size_t>(i) * ray_words_ + r / 64] |= std::uint64_t{1} << (r % 64);
        }
      }
    }
  }

  // The combinatorial test: p and n span a 2-face iff their common zero set
  // has ≥ D − 2 rows and no third ray's zero set contains it. With few rays
  // the rays are scanned; with many, the rays containing the common set are
  // the intersection of its rows' ray sets (BuildRowRays), |common| · R/64
  // word operations instead of R · words.
  bool Adjacent(int p, int n, int R) {
    const std::uint64_t* zp = zero_set(p);
    const std::uint64_t* zn = zero_set(n);
    // The prefilter runs on every pair: count first, store only survivors.
    int count = 0;
    for (int w = 0; w < words_; ++w) count += std::popcount(zp[w] & zn[w]);
    if (count < D() - 2) return false;
    for (int w = 0; w < words_; ++w) common_[w] = zp[w] & zn[w];
    if (R <= kScanRays) {
      if (words_ == 1) {  // the common case (≤ 64 rows), kept to one word
        const std::uint64_t common = common_[0];
        const std::uint64_t* z = out_.zero_sets.data();
        for (int t = 0; t < R; ++t) {
          if ((common & ~z[t]) == 0 && t != p && t != n) return false;
        }
        return true;
      }
      for (int t = 0; t < R; ++t) {
        if (t == p || t == n) continue;
        const std::uint64_t* zt = zero_set(t);
        bool contains = true;
        for (int w = 0; w < words_ && contains; ++w) contains = (common_[w] & ~zt[w]) == 0;
        if (contains) return false;
      }
      return true;
    }
    // Rays tight at every common row, narrowed row by row; adjacent as soon
    // as only p and n are left.
    candidates_.assign(ray_words_, ~std::uint64_t{0});
    for (int w = 0; w < words_; ++w) {
      for (std::uint64_t bits = common_[w]; bits != 0; bits &= bits - 1) {
        const std::uint64_t* rays = &row_rays_[static_cast<std::size_t>(64 * w + std::countr_zero(bits)) * ray_words_];
        std::uint64_t others = 0;
        for (int v = 0; v < ray_words_; ++v) {
          candidates_[v] &= rays[v];
          others |= candidates_[v] & ~(v == p / 64 ? std::uint64_t{1} << (p % 64) : 0) &
                    ~(v == n / 64 ? std::uint64_t{1} << (n % 64) : 0);
        }
        if (others == 0) return true;
      }
    }
    return false;
  }

  static constexpr int kScanRays = 64;  // up to this many rays, scan them

  DdArithmetic<T> arithmetic_;
  int D_ = 0;
  int m_ = 0;
  std::uint64_t budget_ = 0, work_ = 0;  // the word operations a run may do, and has done
  int words_ = 1;
  DdOutput<T> out_;
  std::vector<int> basis_;
  std::vector<bool> in_basis_;
  std::vector<T> echelon_;
  std::vector<int> pivots_;
  std::vector<T> row_;
  std::vector<T> inverse_;
  std::vector<T> values_;
  std::vector<int> signs_;
  std::vector<int> positive_;
  std::vector<int> negative_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<std::uint64_t> common_;
  int ray_words_ = 0;
  std::vector<std::uint64_t> row_rays_;
  std::vector<std::uint64_t> candidates_;
};

}  // namespace actpoly::internal
