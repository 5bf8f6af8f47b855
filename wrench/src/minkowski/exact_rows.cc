#include "exact_rows.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>

#include "actpoly/geometry/demand.h"

namespace actpoly::internal::minkowski {

int SignOfDot(const Integer6& a, const Integer6& b) {
  mpz_class sum = 0;
  for (int k = 0; k < 6; ++k) mpz_addmul(sum.get_mpz_t(), a[k].get_mpz_t(), b[k].get_mpz_t());
  return sgn(sum);
}

namespace {

__extension__ typedef unsigned __int128 Wide;

/** The Mersenne prime 2⁶¹ − 1, whose products reduce by shifts. */
constexpr std::uint64_t kPrime = (std::uint64_t{1} << 61) - 1;

std::uint64_t Reduce(Wide x) {
  const std::uint64_t folded = static_cast<std::uint64_t>(x & kPrime) + static_cast<std::uint64_t>(x >> 61);
  const std::uint64_t once = (folded & kPrime) + (folded >> 61);
  return once >= kPrime ? once - kPrime : once;
}

/** The rank of the rows modulo kPrime (at most their rank): fraction-free
 * elimination, each row scaled by the pivot, which is not zero. */
int RankModPrime(const std::vector<Integer6>& rows) {
  std::array<std::array<std::uint64_t, 6>, 6> M;
  const int count = static_cast<int>(rows.size());
  for (int r = 0; r < count; ++r) {
    for (int k = 0; k < 6; ++k) M[r][k] = mpz_fdiv_ui(rows[r][k].get_mpz_t(), kPrime);
  }
  int rank = 0;
  for (int c = 0; c < 6 && rank < count; ++c) {
    int p = rank;
    while (p < count && M[p][c] == 0) ++p;
    if (p == count) continue;
    std::swap(M[p], M[rank]);
    for (int r = rank + 1; r < count; ++r) {
      const std::uint64_t factor = kPrime - M[r][c];  // −M[r][c]
      for (int k = c; k < 6; ++k) {
        M[r][k] = Reduce(static_cast<Wide>(M[r][k]) * M[rank][c] + static_cast<Wide>(factor) * M[rank][k]);
      }
    }
    ++rank;
  }
  return rank;
}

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
  // Full rank modulo a prime is full rank: most rows checked are
  // independent, and this spares their elimination in big integers.
  if (RankModPrime(rows) == static_cast<int>(rows.size())) return static_cast<int>(rows.size());
  std::array<Integer6, 6> M;
  std::copy(rows.begin(), rows.end(), M.begin());
  std::array<int, 6> pivot_cols{};
  return Eliminate(M.data(), static_cast<int>(rows.size()), pivot_cols);
}

Eigen::Matrix<double, 6, 1> UnitDirection(const Integer6& n) {
  // Entry by entry, each to its own 53 bits (as floating point rounds), all
  // scaled by the largest's power of two: a small entry keeps its precision.
  long top = LONG_MIN;
  std::array<double, 6> mantissa;
  std::array<long, 6> exponent;
  for (int k = 0; k < 6; ++k) {
    mantissa[k] = mpz_get_d_2exp(&exponent[k], n[k].get_mpz_t());
    if (mantissa[k] != 0.0) top = std::max(top, exponent[k]);
  }
  Eigen::Matrix<double, 6, 1> out;
  for (int k = 0; k < 6; ++k) {
    out[k] = mantissa[k] == 0.0 ? 0.0 : std::ldexp(mantissa[k], static_cast<int>(std::max(exponent[k] - top, -2000L)));
  }
  return out.normalized();
}

}  // namespace actpoly::internal::minkowski
