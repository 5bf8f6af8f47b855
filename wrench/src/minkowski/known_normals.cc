#include "known_normals.h"

#include <cmath>
#include <cstdint>

namespace actpoly::internal::minkowski {
namespace {

/** A direction's hash: its entries rounded to 2⁻²⁰ (far beyond the
 * errors of the normals looked up, so that a hyperplane met again rounds
 * alike but within an error of a grid line, when it is only eliminated
 * anew). */
std::uint64_t DirectionHash(const Eigen::Matrix<double, 6, 1>& unit) {
  std::uint64_t h = 0;
  for (int k = 0; k < 6; ++k) {
    h = (h ^ static_cast<std::uint64_t>(std::llround(std::ldexp(unit[k], 20)))) * 0x9e3779b97f4a7c15ULL;
    h ^= h >> 29;
  }
  return h;
}

/** A kept direction's own error (each entry, to double precision). */
constexpr double kRounding = 1e-15;

}  // namespace

const Integer6* KnownNormals::Find(const Eigen::Matrix<double, 6, 1>& unit, double error,
                                   const std::array<const Integer6*, 5>& rows) const {
  const Integer6* found = nullptr;
  index_.Probe(DirectionHash(unit), [&](int id) {
    // Hyperplanes a hair apart (a near-symmetric stance's) round alike:
    // only a direction within the error is checked exactly.
    const Known& known = known_[id];
    const double sign = known.unit.dot(unit) < 0.0 ? -1.0 : 1.0;
    if ((known.unit - sign * unit).lpNorm<Eigen::Infinity>() > error + kRounding) return false;
    const Integer6& n = known.n;
    for (const Integer6* row : rows) {
      if (SignOfDot(n, *row) != 0) return false;
    }
    found = &n;
    return true;
  });
  return found;
}

const Integer6& KnownNormals::Insert(Integer6 n) {
  mpz_class common = 0;
  for (const mpz_class& v : n) mpz_gcd(common.get_mpz_t(), common.get_mpz_t(), v.get_mpz_t());
  for (mpz_class& v : n) mpz_divexact(v.get_mpz_t(), v.get_mpz_t(), common.get_mpz_t());
  const Eigen::Matrix<double, 6, 1> unit = UnitDirection(n);
  const int id = static_cast<int>(known_.size());
  known_.push_back({std::move(n), unit});
  index_.Put(DirectionHash(unit), id);
  index_.Put(DirectionHash(-unit), id);
  return known_.back().n;
}

}  // namespace actpoly::internal::minkowski
