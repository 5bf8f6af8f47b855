#include "actpoly/backends/backend.h"
#include "actpoly/backends/internal/canonical_form.h"
#include "actpoly/geometry/interior.h"
#include "actpoly/geometry/tolerances.h"

namespace actpoly {

ConversionBackend::CoreGenerators ConversionBackend::GeneratorsByPolarity(const Eigen::MatrixXd& A,
                                                                          const Eigen::VectorXd& b) const {
  CoreGenerators result;
  const InscribedBall ball = LargestInscribedBall(HPolytope(A, b));
  const double tol = kRelativeIncidenceTolerance * DataScale(b);
  if (ball.status == LpStatus::kOptimal && ball.radius < -tol) {
    result.status = ConversionStatus::kEmpty;
    return result;
  }
  if (ball.status != LpStatus::kOptimal || ball.radius <= tol) {
    result.status = ConversionStatus::kUnsupported;
    result.message = name() + " needs an interior point; the set is lower-dimensional";
    return result;
  }
  const Eigen::VectorXd& centre = ball.centre;
  const Eigen::VectorXd slack = b - A * centre;
  const Eigen::MatrixXd dual = (A.array().colwise() / slack.array()).matrix().transpose();
  CoreFacets facets = DoFacets(dual, Eigen::MatrixXd(A.cols(), 0));
  if (facets.status != ConversionStatus::kOk) {
    result.status = facets.status;
    result.exact_fallback = facets.exact_fallback;
    result.message = std::move(facets.message);
    return result;
  }
  const Eigen::VectorXd& beta = facets.b;
  if ((beta.array() <= 0.0).any()) {
    result.status = ConversionStatus::kUnsupported;
    result.message = "the set is unbounded; " + name() + " handles bounded sets only";
    return result;
  }
  result.points = (facets.A.array().colwise() / beta.array()).matrix().transpose();
  result.points.colwise() += centre;
  result.rays.resize(A.cols(), 0);
  result.exact_fallback = facets.exact_fallback;
  result.message = std::move(facets.message);
  return result;
}

}  // namespace actpoly
