#include <mutex>
#include <string>
#include <vector>

// cddlib headers rely on setoper.h being included first.
// clang-format off
#include <setoper.h>
#include <cdd.h>
// clang-format on

#include "actpoly/backends/internal/factories.h"
#include "actpoly/backends/internal/rational.h"

namespace actpoly::internal {
namespace {

// cddlib keeps global state (its constants, and scratch inside the DD), so
// Debian's 0.94m is not thread-safe: every call into it holds this lock.
std::mutex& CddMutex() {
  static std::mutex mutex;
  return mutex;
}

void InitialiseCdd() {
  static std::once_flag once;
  std::call_once(once, [] {
    dd_set_global_constants();
    ddf_set_global_constants();
  });
}

// The two arithmetics of libcddgmp behind one shape: dd_* (GMP rationals)
// and ddf_* (C double).
struct CddRational {
  using Matrix = dd_MatrixPtr;
  using Polyhedra = dd_PolyhedraPtr;
  using Error = dd_ErrorType;
  static constexpr dd_RepresentationType kInequality = dd_Inequality;
  static constexpr dd_RepresentationType kGenerator = dd_Generator;
  static constexpr dd_NumberType kNumber = dd_Rational;
  static constexpr Error kNoError = dd_NoError;
  static Matrix Create(long rows, long cols) { return dd_CreateMatrix(rows, cols); }
  // Exact inputs survive the unit normalisation of H-rep rows (rational.h).
  static void Fill(Matrix M, const std::vector<double>& rows, int m, int D) {
    const std::vector<mpq_class> exact = RationaliseRows(rows, m, D);
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < D; ++j) mpq_set(M->matrix[i][j], exact[i * D + j].get_mpq_t());
    }
  }
  static double Get(Matrix M, long i, long j) { return mpq_get_d(M->matrix[i][j]); }
  static Polyhedra Convert(Matrix M, Error* error) { return dd_DDMatrix2Poly(M, error); }
  static Matrix Generators(Polyhedra P) { return dd_CopyGenerators(P); }
  static Matrix Inequalities(Polyhedra P) { return dd_CopyInequalities(P); }
  static bool Linear(Matrix M, long i) { return set_member(i + 1, M->linset); }
  static void Free(Matrix M) { dd_FreeMatrix(M); }
  static void Free(Polyhedra P) { dd_FreePolyhedra(P); }
};

struct CddFloat {
  using Matrix = ddf_MatrixPtr;
  using Polyhedra = ddf_PolyhedraPtr;
  using Error = ddf_ErrorType;
  static constexpr ddf_RepresentationType kInequality = ddf_Inequality;
  static constexpr ddf_RepresentationType kGenerator = ddf_Generator;
  static constexpr ddf_NumberType kNumber = ddf_Real;
  static constexpr Error kNoError = ddf_NoError;
  static Matrix Create(long rows, long cols) { return ddf_CreateMatrix(rows, cols); }
  static void Fill(Matrix M, const std::vector<double>& rows, int m, int D) {
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < D; ++j) dddf_set_d(M->matrix[i][j], rows[i * D + j]);
    }
  }
  static double Get(Matrix M, long i, long j) { return dddf_get_d(M->matrix[i][j]); }
  static Polyhedra Convert(Matrix M, Error* error) { return ddf_DDMatrix2Poly(M, error); }
  static Matrix Generators(Polyhedra P) { return ddf_CopyGenerators(P); }
  static Matrix Inequalities(Polyhedra P) { return ddf_CopyInequalities(P); }
  static bool Linear(Matrix M, long i) { return set_member(i + 1, M->linset); }
  static void Free(Matrix M) { ddf_FreeMatrix(M); }
  static void Free(Polyhedra P) { ddf_FreePolyhedra(P); }
};

// Runs cddlib on the rows [first column | rest] of `input` (cdd's format:
// H-rep rows (b, −a) meaning b − aᵀx ≥ 0; V-rep rows (1, v) and (0, r)) and
// returns the converted rows, a linearity row expanded into both signs.
template <typename Api>
bool RunCdd(const Eigen::MatrixXd& input, bool generators_in, Eigen::MatrixXd& output, std::string& message) {
  const std::lock_guard<std::mutex> lock(CddMutex());
  InitialiseCdd();
  typename Api::Matrix M = Api::Create(input.rows(), input.cols());
  M->representation = generators_in ? Api::kGenerator : Api::kInequality;
  M->numbtype = Api::kNumber;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = input;
  Api::Fill(M, std::vector<double>(row_major.data(), row_major.data() + row_major.size()),
            static_cast<int>(input.rows()), static_cast<int>(input.cols()));
  typename Api::Error error = Api::kNoError;
  typename Api::Polyhedra P = Api::Convert(M, &error);
  Api::Free(M);
  if (error != Api::kNoError || P == nullptr) {
    if (P != nullptr) Api::Free(P);
    message = "cddlib error code " + std::to_string(static_cast<int>(error));
    return false;
  }
  typename Api::Matrix out = generators_in ? Api::Inequalities(P) : Api::Generators(P);
  std::vector<Eigen::VectorXd> rows;
  for (long i = 0; i < out->rowsize; ++i) {
    Eigen::VectorXd row(out->colsize);
    for (long j = 0; j < out->colsize; ++j) row(j) = Api::Get(out, i, j);
    rows.push_back(row);
    if (Api::Linear(out, i)) rows.push_back(-row);
  }
  Api::Free(out);
  Api::Free(P);
  output.resize(static_cast<Eigen::Index>(rows.size()), input.cols());
  for (std::size_t i = 0; i < rows.size(); ++i) output.row(static_cast<Eigen::Index>(i)) = rows[i];
  return true;
}

class CddBackend final : public ConversionBackend {
 public:
  explicit CddBackend(bool exact)
      : ConversionBackend(exact ? "cdd_exact" : "cdd", {.unbounded = true, .exact = exact}), exact_(exact) {}

 protected:
  CoreFacets DoFacets(const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays) const final {
    const Eigen::Index k = points.rows();
    Eigen::MatrixXd input(points.cols() + rays.cols(), k + 1);
    input.topRows(points.cols()) << Eigen::VectorXd::Ones(points.cols()), points.transpose();
    input.bottomRows(rays.cols()) << Eigen::VectorXd::Zero(rays.cols()), rays.transpose();
    CoreFacets result;
    Eigen::MatrixXd out;
    if (!Run(input, true, out, result.message)) {
      result.status = ConversionStatus::kNumericalFailure;
      return result;
    }
    // Rows (β, −a): aᵀx ≤ β.
    result.A = -out.rightCols(k);
    result.b = out.col(0);
    return result;
  }

  CoreGenerators DoGenerators(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) const final {
    const Eigen::Index k = A.cols();
    Eigen::MatrixXd input(A.rows(), k + 1);
    input << b, -A;
    CoreGenerators result;
    Eigen::MatrixXd out;
    if (!Run(input, false, out, result.message)) {
      result.status = ConversionStatus::kNumericalFailure;
      return result;
    }
    std::vector<Eigen::Index> points;
    std::vector<Eigen::Index> rays;
    // cdd returns t = 1 for points (exactly, in rational mode) and t = 0 for rays.
    for (Eigen::Index i = 0; i < out.rows(); ++i) {
      (out(i, 0) > 1e-12 * out.row(i).cwiseAbs().maxCoeff() ? points : rays).push_back(i);
    }
    if (points.empty() && (rays.empty() || b.minCoeff() < 0.0)) {
      result.status = ConversionStatus::kEmpty;
      return result;
    }
    result.points = out(points, Eigen::seqN(1, k)).transpose();
    for (Eigen::Index j = 0; j < result.points.cols(); ++j) result.points.col(j) /= out(points[j], 0);
    // For a cone (b = 0) cdd lists the rays only; its apex is the origin.
    if (points.empty()) result.points = Eigen::MatrixXd::Zero(k, 1);
    result.rays = out(rays, Eigen::seqN(1, k)).transpose();
    return result;
  }

 private:
  bool Run(const Eigen::MatrixXd& input, bool generators_in, Eigen::MatrixXd& out, std::string& message) const {
    return exact_ ? RunCdd<CddRational>(input, generators_in, out, message)
                  : RunCdd<CddFloat>(input, generators_in, out, message);
  }

  bool exact_;
};

}  // namespace

std::unique_ptr<ConversionBackend> MakeCddBackend(bool exact) { return std::make_unique<CddBackend>(exact); }

}  // namespace actpoly::internal
