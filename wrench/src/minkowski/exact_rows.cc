#include "exact_rows.h"

#include <algorithm>

#include "actpoly/geometry/demand.h"

namespace actpoly::internal::minkowski {

Integer6 PositiveIntegerMultiple(const std::array<mpq_class, 6>& x) {
  mpz_class scale = 1;
  for (const mpq_class& q : x) mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), q.get_den_mpz_t());
  Integer6 out;
  mpz_class common = 0;
  for (int k = 0; k < 6; ++k) {
    out[k] = x[k].get_num() * (scale / x[k].get_den());
    mpz_gcd(common.get_mpz_t(), common.get_mpz_t(), out[k].get_mpz_t());
  }
  if (common > 1) {
    for (mpz_class& v : out) mpz_divexact(v.get_mpz_t(), v.get_mpz_t(), common.get_mpz_t());
  }
  return out;
}

int SignOfDot(const Integer6& a, const Integer6& b) {
  mpz_class sum = 0;
  for (int k = 0; k < 6; ++k) mpz_addmul(sum.get_mpz_t(), a[k].get_mpz_t(), b[k].get_mpz_t());
  return sgn(sum);
}

namespace {

/** Bareiss' fraction-free elimination of `count` rows in place: the rank,
 * and the pivot columns in order. */
int Eliminate(Integer6* M, int count, std::array<int, 6>& pivot_cols) {
  mpz_class previous = 1, t;
  int rank = 0;
  for (int c = 0; c < 6 && rank < count; ++c) {
    int p = rank;
    while (p < count && sgn(M[p][c]) == 0) ++p;
    if (p == count) continue;
    std::swap(M[p], M[rank]);
    for (int r = rank + 1; r < count; ++r) {
      for (int k = c + 1; k < 6; ++k) {
        // M[r][k] = (pivot · M[r][k] − M[r][c] · M[rank][k]) / previous, exact.
        t = M[rank][c] * M[r][k];
        mpz_submul(t.get_mpz_t(), M[r][c].get_mpz_t(), M[rank][k].get_mpz_t());
        mpz_divexact(M[r][k].get_mpz_t(), t.get_mpz_t(), previous.get_mpz_t());
      }
      M[r][c] = 0;
    }
    previous = M[rank][c];
    pivot_cols[rank++] = c;
  }
  return rank;
}

}  // namespace

int IntegerNullVector(std::array<Integer6, 5> rows, Integer6* n) {
  std::array<int, 6> pivot_cols{};
  const int rank = Eliminate(rows.data(), 5, pivot_cols);
  if (rank != 5) return rank;
  int free = 0;
  for (int r = 0; r < 5 && pivot_cols[r] == free; ++r) ++free;
  // x_free = the last pivot (± the pivot block's determinant), and back
  // substitution: Cramer's rule makes every quotient exact.
  const mpz_class D = rows[4][pivot_cols[4]];
  Integer6& x = *n;
  for (mpz_class& v : x) v = 0;
  x[free] = D;
  mpz_class t;
  for (int k = 4; k >= 0; --k) {
    t = -rows[k][free] * D;
    for (int j = k + 1; j < 5; ++j)
      mpz_submul(t.get_mpz_t(), rows[k][pivot_cols[j]].get_mpz_t(), x[pivot_cols[j]].get_mpz_t());
    mpz_divexact(x[pivot_cols[k]].get_mpz_t(), t.get_mpz_t(), rows[k][pivot_cols[k]].get_mpz_t());
  }
  return rank;
}

int IntegerRank(const std::vector<Integer6>& rows) {
  ACTPOLY_DEMAND(rows.size() <= 6);
  std::array<Integer6, 6> M;
  std::copy(rows.begin(), rows.end(), M.begin());
  std::array<int, 6> pivot_cols{};
  return Eliminate(M.data(), static_cast<int>(rows.size()), pivot_cols);
}

Eigen::Matrix<double, 6, 1> UnitDirection(const Integer6& n) {
  size_t bits = 0;
  for (const mpz_class& v : n) bits = std::max(bits, mpz_sizeinbase(v.get_mpz_t(), 2));
  const mp_bitcnt_t shift = bits > 60 ? bits - 60 : 0;
  Eigen::Matrix<double, 6, 1> out;
  mpz_class t;
  for (int k = 0; k < 6; ++k) {
    mpz_tdiv_q_2exp(t.get_mpz_t(), n[k].get_mpz_t(), shift);
    out[k] = t.get_d();
  }
  return out.normalized();
}

namespace {

using Quad = __float128;
using Quad6 = std::array<Quad, 6>;

/** v's direction in quadruple precision: its leading 113 bits, each entry
 * scaled by the same power of two. */
Quad6 ToQuad(const Integer6& v) {
  size_t bits = 0;
  for (const mpz_class& x : v) bits = std::max(bits, mpz_sizeinbase(x.get_mpz_t(), 2));
  const mp_bitcnt_t shift = bits > 112 ? bits - 112 : 0;
  Quad6 out;
  mpz_class t, high, low;
  for (int k = 0; k < 6; ++k) {
    mpz_tdiv_q_2exp(t.get_mpz_t(), v[k].get_mpz_t(), shift);
    const bool negative = sgn(t) < 0;
    if (negative) t = -t;
    mpz_tdiv_q_2exp(high.get_mpz_t(), t.get_mpz_t(), 64);
    mpz_tdiv_r_2exp(low.get_mpz_t(), t.get_mpz_t(), 64);
    const Quad value = static_cast<Quad>(mpz_get_ui(high.get_mpz_t())) * 18446744073709551616.0 +
                       static_cast<Quad>(mpz_get_ui(low.get_mpz_t()));
    out[k] = negative ? -value : value;
  }
  return out;
}

Quad Dot(const Quad6& a, const Quad6& b) {
  Quad sum = 0;
  for (int k = 0; k < 6; ++k) sum += a[k] * b[k];
  return sum;
}

/** The rational residual: w = r − Rᵀc with (R Rᵀ) c = R r. */
Eigen::Matrix<double, 6, 1> ExactResidualDirection(const std::vector<Integer6>& rows, const Integer6& r) {
  const int k = static_cast<int>(rows.size());
  std::vector<std::vector<mpq_class>> A(k, std::vector<mpq_class>(k + 1));
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      mpz_class dot = 0;
      for (int q = 0; q < 6; ++q) mpz_addmul(dot.get_mpz_t(), rows[i][q].get_mpz_t(), rows[j][q].get_mpz_t());
      A[i][j] = dot;
    }
    mpz_class dot = 0;
    for (int q = 0; q < 6; ++q) mpz_addmul(dot.get_mpz_t(), rows[i][q].get_mpz_t(), r[q].get_mpz_t());
    A[i][k] = dot;
  }
  for (int c = 0; c < k; ++c) {
    // The Gram matrix of independent rows is positive definite: no pivoting.
    for (int i = 0; i < k; ++i) {
      if (i == c || sgn(A[i][c]) == 0) continue;
      const mpq_class factor = A[i][c] / A[c][c];
      for (int j = c; j <= k; ++j) A[i][j] -= factor * A[c][j];
    }
  }
  std::array<mpq_class, 6> w;
  for (int q = 0; q < 6; ++q) {
    w[q] = r[q];
    for (int i = 0; i < k; ++i) w[q] -= (A[i][k] / A[i][i]) * rows[i][q];
  }
  const Integer6 integer = PositiveIntegerMultiple(w);
  if (std::all_of(integer.begin(), integer.end(), [](const mpz_class& x) { return sgn(x) == 0; })) {
    return Eigen::Matrix<double, 6, 1>::Zero();
  }
  return UnitDirection(integer);
}

}  // namespace

Eigen::Matrix<double, 6, 1> ResidualDirection(const std::vector<Integer6>& rows, const Integer6& r) {
  // Gram–Schmidt twice against the rows, without square roots.
  std::vector<Quad6> basis;
  for (const Integer6& row : rows) {
    Quad6 q = ToQuad(row);
    for (int pass = 0; pass < 2; ++pass) {
      for (const Quad6& b : basis) {
        const Quad f = Dot(b, q) / Dot(b, b);
        for (int k = 0; k < 6; ++k) q[k] -= f * b[k];
      }
    }
    basis.push_back(q);
  }
  const Quad6 start = ToQuad(r);
  Quad6 w = start;
  for (int pass = 0; pass < 2; ++pass) {
    for (const Quad6& b : basis) {
      const Quad f = Dot(b, w) / Dot(b, b);
      for (int k = 0; k < 6; ++k) w[k] -= f * b[k];
    }
  }
  // |w|² against |r|²: a residual above 1e-20 of r's length is
  // one quadruple precision resolves (its error is ~1e-32 of it).
  if (Dot(w, w) < static_cast<Quad>(1e-40) * Dot(start, start)) {
    // Usually r is in the rows' span exactly (a tie of the data): rank
    // says so faster than the rational residual.
    std::vector<Integer6> all = rows;
    all.push_back(r);
    if (IntegerRank(all) == static_cast<int>(rows.size())) return Eigen::Matrix<double, 6, 1>::Zero();
    return ExactResidualDirection(rows, r);
  }
  Eigen::Matrix<double, 6, 1> out;
  Quad largest = 0;
  for (const Quad x : w) largest = std::max(largest, x < 0 ? -x : x);
  for (int k = 0; k < 6; ++k) out[k] = static_cast<double>(w[k] / largest);
  return out.normalized();
}

}  // namespace actpoly::internal::minkowski
