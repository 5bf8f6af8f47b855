#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace actpoly::internal {

/**
 * A sparse matrix by rows, every row padded with zeros to the same width (a
 * loop per row then has one trip count: a varying one is mispredicted): row
 * i's nonzeros are value[i·width + t] in column[i·width + t], t <
 * nonzeros[i] ≤ width. The lifted systems DualSimplex solves are
 * block-sparse: 4 of 13 entries per row of A, 8 per row of C.
 */
struct SparseRows {
  explicit SparseRows(const Eigen::MatrixXd& M)
      : rows(static_cast<int>(M.rows())),
        width(M.rows() > 0 ? static_cast<int>((M.array() != 0.0).rowwise().count().maxCoeff()) : 0),
        column(static_cast<std::size_t>(rows) * static_cast<std::size_t>(width), 0),
        value(column.size(), 0.0),
        nonzeros(static_cast<std::size_t>(rows), 0) {
    for (int i = 0; i < rows; ++i) {
      std::size_t entry = First(i);
      for (Eigen::Index j = 0; j < M.cols(); ++j) {
        if (M(i, j) == 0.0) continue;
        column[entry] = static_cast<int>(j);
        value[entry++] = M(i, j);
      }
      nonzeros[static_cast<std::size_t>(i)] = static_cast<int>(entry - First(i));
    }
  }

  /** Row i's values from row i of M (a matrix of this one's shape), read
   * at this pattern's positions, when M's row has its nonzeros there and
   * nowhere else; false (the row's values then partly replaced) when not. */
  bool RefillRow(int i, const Eigen::MatrixXd& M) {
    int count = 0;
    for (Eigen::Index j = 0; j < M.cols(); ++j) count += M(i, j) != 0.0;
    if (count != nonzeros[static_cast<std::size_t>(i)]) return false;
    for (std::size_t e = First(i); e < First(i) + static_cast<std::size_t>(count); ++e) {
      value[e] = M(i, column[e]);
      if (value[e] == 0.0) return false;
    }
    return true;
  }

  /** The index of row i's first entry in `column` and `value`. */
  std::size_t First(int i) const { return static_cast<std::size_t>(i) * static_cast<std::size_t>(width); }

  /** Row i · v. */
  double Dot(int i, const Eigen::VectorXd& v) const {
    double dot = 0.0;
    for (std::size_t e = First(i); e < First(i + 1); ++e) dot += value[e] * v[column[e]];
    return dot;
  }

  /** out ← M v. */
  void Product(const Eigen::VectorXd& v, double* out) const {
    for (int i = 0; i < rows; ++i) out[i] = Dot(i, v);
  }

  int rows, width;
  std::vector<int> column;
  std::vector<double> value;
  std::vector<int> nonzeros;
};

}  // namespace actpoly::internal
