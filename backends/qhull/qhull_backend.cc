#include <cstdio>
#include <string>
#include <vector>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "actpoly/backends/internal/factories.h"

namespace actpoly::internal {
namespace {

class QhullBackend final : public ConversionBackend {
 public:
  QhullBackend() : ConversionBackend("qhull", {.unbounded = false, .exact = false, .needs_interior_point = true}) {}

 protected:
  CoreFacets DoFacets(const Eigen::MatrixXd& points, const Eigen::MatrixXd& rays) const final {
    CoreFacets result;
    if (rays.cols() > 0) {
      result.status = ConversionStatus::kUnsupported;
      result.message = "qhull does not take rays";
      return result;
    }
    if (points.rows() == 1) {  // qhull starts at 2-D; a segment's facets are its ends
      result.A = Eigen::Vector2d(1.0, -1.0);
      result.b = Eigen::Vector2d(points.maxCoeff(), -points.minCoeff());
      return result;
    }
    Eigen::VectorXd offsets;
    if (!QhullFacets(points, result.A, offsets, result)) return result;
    result.b = -offsets;
    return result;
  }

  CoreGenerators DoGenerators(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) const final {
    return GeneratorsByPolarity(A, b);
  }

 private:
  // The facets { x : nᵀx + offset ≤ 0 } of conv(points) (k × n, full-
  // dimensional, k ≥ 2) from qhull with its default options: facets merged
  // into true (non-simplicial) ones, no QbB scaling. Reentrant: one qhT per call.
  // On failure, sets result's status and message and returns false.
  static bool QhullFacets(const Eigen::MatrixXd& points, Eigen::MatrixXd& normals, Eigen::VectorXd& offsets,
                          CoreOutcome& result) {
    std::string& message = result.message;
    const int dim = static_cast<int>(points.rows());
    std::vector<coordT> coordinates(points.data(), points.data() + points.size());  // column-major = point-major
    FILE* errors = std::tmpfile();
    qhT qh_storage;
    qhT* qh = &qh_storage;
    qh_zero(qh, errors);
    char options[] = "qhull";
    const int exit_code =
        qh_new_qhull(qh, dim, static_cast<int>(points.cols()), coordinates.data(), False, options, nullptr, errors);
    bool ok = exit_code == 0;
    if (ok) {
      std::vector<facetT*> facets;
      facetT* facet;
      FORALLfacets { facets.push_back(facet); }
      normals.resize(static_cast<Eigen::Index>(facets.size()), dim);
      offsets.resize(static_cast<Eigen::Index>(facets.size()));
      for (std::size_t f = 0; f < facets.size(); ++f) {
        for (int c = 0; c < dim; ++c) normals(static_cast<Eigen::Index>(f), c) = facets[f]->normal[c];
        offsets(static_cast<Eigen::Index>(f)) = facets[f]->offset;
      }
    } else if (errors != nullptr) {
      std::rewind(errors);
      char line[256] = {0};
      if (std::fgets(line, sizeof(line), errors) != nullptr) message = line;
      message = "qhull exit code " + std::to_string(exit_code) + ": " + message;
    }
    qh_freeqhull(qh, !qh_ALL);
    int still_long = 0;
    int total_long = 0;
    qh_memfreeshort(qh, &still_long, &total_long);
    if (errors != nullptr) std::fclose(errors);
    if (!ok) result.status = ConversionStatus::kNumericalFailure;
    return ok;
  }
};

}  // namespace

std::unique_ptr<ConversionBackend> MakeQhullBackend() { return std::make_unique<QhullBackend>(); }

}  // namespace actpoly::internal
