#pragma once

// The exact normals a sum's decisions have made, found again by direction:
// the choices of faces on one hyperplane (a degenerate facet, a ridge
// within one) share one null vector, checked against each choice's rows
// instead of eliminated again, and kept primitive (the smallest integers of
// its direction) for the signs taken from it.

#include <Eigen/Core>
#include <array>
#include <deque>

#include "exact_rows.h"
#include "hash_table.h"

namespace actpoly::internal::minkowski {

class KnownNormals {
 public:
  /** A kept normal orthogonal to each of the rows, exactly, whose
   * direction rounds as `unit`'s and is within `error` of it (each entry;
   * either sign); null if none. With the rows independent it is their null
   * vector. */
  const Integer6* Find(const Eigen::Matrix<double, 6, 1>& unit, double error,
                       const std::array<const Integer6*, 5>& rows) const;

  /** Forgets every normal. */
  void Clear() {
    index_.Clear();
    known_.clear();
  }

  /** Keeps n (non-zero), divided by the gcd of its entries; the kept one. */
  const Integer6& Insert(Integer6 n);

 private:
  struct Known {
    Integer6 n;
    Eigen::Matrix<double, 6, 1> unit;  // its direction, in doubles
  };
  HashSlots index_;          // by the rounded direction, both signs
  std::deque<Known> known_;  // stable addresses
};

}  // namespace actpoly::internal::minkowski
