#include "actpoly/backends/internal/rational.h"

#include <cmath>
#include <limits>

namespace actpoly::internal {

mpq_class Rationalise(double x) {
  if (x == 0.0 || std::abs(x) > 1e9 || x == std::floor(x)) return mpq_class(x);
  const double allowed = 4.0 * std::numeric_limits<double>::epsilon() * std::abs(x);
  long long p_prev = 1, q_prev = 0;  // convergent k − 1
  long long p = static_cast<long long>(std::floor(x)), q = 1;
  double remainder = x - std::floor(x);
  for (int iteration = 0; iteration < 64; ++iteration) {
    if (std::abs(x - static_cast<double>(p) / static_cast<double>(q)) <= allowed)
      return mpq_class(mpz_class(static_cast<long>(p)), mpz_class(static_cast<long>(q)));
    if (remainder == 0.0) break;
    const double inverse = 1.0 / remainder;
    const double a = std::floor(inverse);
    if (a > 1e7) break;
    const long long term = static_cast<long long>(a);
    const long long p_next = term * p + p_prev;
    const long long q_next = term * q + q_prev;
    if (q_next > 10'000'000) break;
    p_prev = p;
    q_prev = q;
    p = p_next;
    q = q_next;
    remainder = inverse - a;
  }
  return mpq_class(x);
}

std::vector<mpq_class> RationaliseRows(const std::vector<double>& M, int m, int D) {
  std::vector<mpq_class> exact(M.size());
  for (int i = 0; i < m; ++i) {
    double largest = 0.0;
    for (int k = 0; k < D; ++k) largest = std::max(largest, std::abs(M[i * D + k]));
    for (int k = 0; k < D; ++k) exact[i * D + k] = Rationalise(largest > 0.0 ? M[i * D + k] / largest : 0.0);
  }
  return exact;
}

}  // namespace actpoly::internal
