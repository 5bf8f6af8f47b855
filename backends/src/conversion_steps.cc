#include "conversion_steps.h"

#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>

#include "actpoly/geometry/tolerances.h"

namespace actpoly::internal {
namespace {

// The largest (M x)_i − rhs_i over the columns x of X (or, for rays,
// scale · (M x)_i), in absolute value when two_sided. Column-oriented loops
// that the compiler vectorises: this runs on every conversion.
double WorstRow(const Eigen::MatrixXd& M, const Eigen::VectorXd& rhs, const Eigen::MatrixXd& X, bool rays,
                double scale, bool two_sided) {
  if (M.cols() == 0) return 0.0;  // no rows survive in R⁰ (zero rows are dropped)
  constexpr Eigen::Index kBlock = 32;  // rows per pass, kept on the stack
  std::array<double, kBlock> value;
  double worst = 0.0;
  for (Eigen::Index first = 0; first < M.rows(); first += kBlock) {
    const Eigen::Index rows = std::min(kBlock, M.rows() - first);
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
      // The first column initialises (a zeroing loop would become a memset).
      for (Eigen::Index k = 0; k < M.cols(); ++k) {
        const double* column = M.col(k).data() + first;
        const double x = X(k, j);
        for (Eigen::Index i = 0; i < rows; ++i) value[i] = (k == 0 ? 0.0 : value[i]) + column[i] * x;
      }
      for (Eigen::Index i = 0; i < rows; ++i) {
        const double v = rays ? scale * value[i] : value[i] - rhs[first + i];
        worst = std::max(worst, two_sided ? std::abs(v) : v);
      }
    }
  }
  return worst;
}

std::string FormatScientific(double value) {
  std::ostringstream text;
  text << std::scientific << std::setprecision(3) << value;
  return text.str();
}

}  // namespace

void NormaliseRows(Eigen::MatrixXd& A, Eigen::VectorXd& b, std::vector<int>& index, double zero) {
  std::vector<int> kept;
  for (int i = 0; i < A.rows(); ++i) {
    const double norm = A.row(i).norm();
    if (norm <= zero) continue;
    A.row(i) /= norm;
    b(i) /= norm;
    kept.push_back(i);
  }
  if (static_cast<int>(kept.size()) == A.rows()) return;
  A = A(kept, Eigen::all).eval();
  b = b(kept).eval();
  std::vector<int> kept_index;
  for (const int i : kept) kept_index.push_back(index[i]);
  index = std::move(kept_index);
}

std::vector<int> Iota(Eigen::Index n) {
  std::vector<int> values(static_cast<std::size_t>(n));
  for (int i = 0; i < static_cast<int>(values.size()); ++i) values[i] = i;
  return values;
}

Eigen::MatrixXd NormaliseColumns(Eigen::MatrixXd M) {
  for (Eigen::Index j = 0; j < M.cols(); ++j) M.col(j).normalize();
  return M;
}

std::pair<Eigen::MatrixXd, Eigen::MatrixXd> RowSpaceAndKernel(const Eigen::MatrixXd& M, double relative_tol) {
  const Eigen::Index n = M.cols();
  if (M.rows() == 0) return {Eigen::MatrixXd(n, 0), Eigen::MatrixXd::Identity(n, n)};
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullV);
  svd.setThreshold(relative_tol);
  const Eigen::Index rank = svd.rank();
  return {svd.matrixV().leftCols(rank), svd.matrixV().rightCols(n - rank)};
}

std::vector<int> PivotCoordinates(const Eigen::MatrixXd& basis) {
  if (basis.cols() == 0 || basis.rows() == 0) return {};  // Eigen's QR does not take empty matrices
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(basis.transpose());
  std::vector<int> pivots;
  for (Eigen::Index j = 0; j < basis.cols(); ++j) pivots.push_back(static_cast<int>(qr.colsPermutation().indices()(j)));
  std::sort(pivots.begin(), pivots.end());
  return pivots;
}

void SetEmpty(Conversion& out, int dimension) {
  out.status = ConversionStatus::kEmpty;
  out.h_rep = HPolytope::MakeEmpty(dimension);
  out.v_rep = VPolytope::MakeEmpty(dimension);
  out.incidence = {};
  out.diagnostics.verified = true;
}

double MaxViolation(const HPolytope& H, const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays, double scale) {
  return std::max({WorstRow(H.A(), H.b(), points, false, scale, false), WorstRow(H.A(), H.b(), rays, true, scale, false),
                   WorstRow(H.C(), H.d(), points, false, scale, true), WorstRow(H.C(), H.d(), rays, true, scale, true)});
}

void Verify(double violation, double scale, bool nonempty, const std::string& what, Conversion& out) {
  out.diagnostics.verified = violation <= kRelativeVerificationTolerance * scale && nonempty;
  if (out.diagnostics.verified) return;
  out.status = ConversionStatus::kVerificationFailed;
  std::string& message = out.diagnostics.message;
  if (!message.empty()) message += "; ";
  message += "an ";
  message += what;
  message += " by ";
  message += FormatScientific(violation);
}

}  // namespace actpoly::internal
