#include "glpk_lp.h"

#include <glpk.h>

#include <vector>

namespace actpoly::testing {

LinearProgramResult SolveWithGlpk(const Eigen::VectorXd& c, const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                  const Eigen::MatrixXd& C, const Eigen::VectorXd& d) {
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  const int n = static_cast<int>(c.size());
  const int m = static_cast<int>(A.rows() + C.rows());
  glp_add_cols(lp, n);
  for (int j = 0; j < n; ++j) {
    glp_set_col_bnds(lp, j + 1, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp, j + 1, c[j]);
  }
  if (m > 0) glp_add_rows(lp, m);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  for (int i = 0; i < m; ++i) {
    const bool equality = i >= A.rows();
    const Eigen::RowVectorXd row = equality ? C.row(i - A.rows()) : A.row(i);
    if (equality) {
      glp_set_row_bnds(lp, i + 1, GLP_FX, d[i - A.rows()], d[i - A.rows()]);
    } else {
      glp_set_row_bnds(lp, i + 1, GLP_UP, 0.0, b[i]);
    }
    for (int j = 0; j < n; ++j) {
      if (row[j] == 0.0) continue;
      ia.push_back(i + 1);
      ja.push_back(j + 1);
      ar.push_back(row[j]);
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parameters;
  glp_init_smcp(&parameters);
  parameters.msg_lev = GLP_MSG_OFF;
  parameters.presolve = GLP_ON;
  LinearProgramResult result;
  const int code = glp_simplex(lp, &parameters);
  const int status = glp_get_status(lp);
  if (code == 0 && status == GLP_OPT) {
    result.status = LpStatus::kOptimal;
    result.value = glp_get_obj_val(lp);
    result.x.resize(n);
    for (int j = 0; j < n; ++j) result.x[j] = glp_get_col_prim(lp, j + 1);
  } else if (status == GLP_UNBND) {
    result.status = LpStatus::kUnbounded;
  } else if (code == GLP_ENOPFS || status == GLP_NOFEAS || status == GLP_INFEAS) {
    result.status = LpStatus::kInfeasible;
  } else {
    result.status = LpStatus::kIterationLimit;
  }
  glp_delete_prob(lp);
  return result;
}

}  // namespace actpoly::testing
