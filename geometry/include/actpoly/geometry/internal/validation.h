#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>

/** @file
 * Argument checks shared by the modules. Each throws std::invalid_argument
 * with a message that names the argument and the offending value.
 */

namespace actpoly::internal {

/** Whether every entry is finite (one branch-free pass). */
bool AllFinite(const Eigen::Ref<const Eigen::MatrixXd>& values);

/** @throws std::invalid_argument naming `name` and the first non-finite
 * entry (the message is built, and the culprit looked for, only then). */
[[noreturn]] void ThrowNotFinite(std::string_view name, const Eigen::Ref<const Eigen::MatrixXd>& values);

/** @throws std::invalid_argument naming `name` and the first non-finite entry. */
inline void CheckFinite(std::string_view name, const Eigen::Ref<const Eigen::MatrixXd>& values) {
  if (!AllFinite(values)) ThrowNotFinite(name, values);
}

/** @throws std::invalid_argument unless `rows` × `cols` matches the expected size
 * (a negative expected count matches anything). */
void CheckSize(std::string_view name, Eigen::Index rows, Eigen::Index cols, Eigen::Index expected_rows,
               Eigen::Index expected_cols);

/** @throws std::invalid_argument naming both arguments and the first index i
 * with lower[i] > upper[i] (or a NaN). */
void CheckOrdered(std::string_view lower_name, const Eigen::Ref<const Eigen::VectorXd>& lower,
                  std::string_view upper_name, const Eigen::Ref<const Eigen::VectorXd>& upper);

/** @throws std::invalid_argument unless tol is finite and ≥ 0. */
void CheckTolerance(std::string_view name, double tol);

/** The bytes of the file at `path`, reading at most max_bytes + 1 of them
 * (so that /dev/zero ends too).
 * @throws std::invalid_argument "<what> '<path>' cannot be read" or "… is
 * larger than <max_bytes> bytes". */
std::string ReadBoundedFile(const std::string& path, std::size_t max_bytes, std::string_view what);

}  // namespace actpoly::internal
