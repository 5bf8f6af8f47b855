#include "actpoly/geometry/internal/validation.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "actpoly/geometry/internal/clones.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {

double DataScale(const Eigen::Ref<const Eigen::MatrixXd>& values) {
  const double largest = values.size() == 0 ? 0.0 : values.cwiseAbs().maxCoeff();
  return largest > 0.0 ? largest : 1.0;
}

namespace internal {

namespace {

// A double is NaN or ±∞ exactly when its 11 exponent bits are all set, and
// adding 1 to them then carries into the top bit: the OR of those sums
// over x[0…count) has its top bit set iff some entry is not finite. Integer
// operations only, which the compiler vectorises.
ACTPOLY_CLONES std::uint64_t ExponentCarries(const double* x, Eigen::Index count) {
  constexpr std::uint64_t kExponent = 0x7ff0000000000000, kExponentOne = 0x0010000000000000;
  std::uint64_t out = 0;
  for (Eigen::Index i = 0; i < count; ++i) out |= (std::bit_cast<std::uint64_t>(x[i]) & kExponent) + kExponentOne;
  return out;
}

}  // namespace

bool AllFinite(const Eigen::Ref<const Eigen::MatrixXd>& values) {
  // Contiguous (most are): one pass over every entry.
  if (values.outerStride() == values.rows()) return (ExponentCarries(values.data(), values.size()) >> 63) == 0;
  std::uint64_t carries = 0;
  for (Eigen::Index j = 0; j < values.cols(); ++j) carries |= ExponentCarries(values.col(j).data(), values.rows());
  return (carries >> 63) == 0;
}

void ThrowNotFinite(std::string_view name, const Eigen::Ref<const Eigen::MatrixXd>& values) {
  for (Eigen::Index j = 0; j < values.cols(); ++j) {
    for (Eigen::Index i = 0; i < values.rows(); ++i) {
      if (!std::isfinite(values(i, j))) {
        std::ostringstream message;
        message << name << "(" << i << ", " << j << ") = " << values(i, j) << " is not finite";
        throw std::invalid_argument(message.str());
      }
    }
  }
  throw std::logic_error("ThrowNotFinite: every entry of " + std::string(name) + " is finite");
}

void CheckOrdered(std::string_view lower_name, const Eigen::Ref<const Eigen::VectorXd>& lower,
                  std::string_view upper_name, const Eigen::Ref<const Eigen::VectorXd>& upper) {
  for (Eigen::Index i = 0; i < lower.size() && i < upper.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      std::ostringstream message;
      message << lower_name << "[" << i << "] = " << lower[i] << " exceeds " << upper_name << "[" << i
              << "] = " << upper[i];
      throw std::invalid_argument(message.str());
    }
  }
}

void CheckSize(std::string_view name, Eigen::Index rows, Eigen::Index cols, Eigen::Index expected_rows,
               Eigen::Index expected_cols) {
  const bool rows_ok = expected_rows < 0 || rows == expected_rows;
  const bool cols_ok = expected_cols < 0 || cols == expected_cols;
  if (rows_ok && cols_ok) return;
  std::ostringstream message;
  message << name << " has size " << rows << " x " << cols << ", expected "
          << (expected_rows < 0 ? std::string("any") : std::to_string(expected_rows)) << " x "
          << (expected_cols < 0 ? std::string("any") : std::to_string(expected_cols));
  throw std::invalid_argument(message.str());
}

void CheckTolerance(std::string_view name, double tol) {
  if (std::isfinite(tol) && tol >= 0.0) return;
  std::ostringstream message;
  message << name << " = " << tol << " must be finite and >= 0";
  throw std::invalid_argument(message.str());
}

std::string ReadBoundedFile(const std::string& path, std::size_t max_bytes, std::string_view what) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::invalid_argument(std::string(what) + " '" + path + "' cannot be read");
  // In pieces, so that a kilobyte file costs a kilobyte, and a file that
  // never ends (/dev/zero) stops one piece past the bound.
  constexpr std::size_t kPiece = 1 << 16;
  std::string text;
  while (file && text.size() <= max_bytes) {
    const std::size_t size = text.size();
    text.resize(size + kPiece);
    file.read(text.data() + size, static_cast<std::streamsize>(kPiece));
    text.resize(size + static_cast<std::size_t>(file.gcount()));
  }
  if (text.size() > max_bytes) {
    throw std::invalid_argument(std::string(what) + " '" + path + "' is larger than " + std::to_string(max_bytes) +
                                " bytes");
  }
  return text;
}

}  // namespace internal
}  // namespace actpoly
