#pragma once

// Eigen values as JSON, for the files actpoly writes.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

namespace actpoly::internal {

using Json = nlohmann::ordered_json;

/** A vector as a list of numbers. */
inline Json JsonList(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return Json(std::vector<double>(v.data(), v.data() + v.size()));
}

/** A matrix as a list of its rows. */
inline Json JsonRows(const Eigen::Ref<const Eigen::MatrixXd>& M) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) rows.push_back(JsonList(M.row(i).transpose()));
  return rows;
}

/** The columns of a matrix (points, vertices) as a list of points. */
inline Json JsonPoints(const Eigen::Ref<const Eigen::MatrixXd>& columns) { return JsonRows(columns.transpose()); }

}  // namespace actpoly::internal
