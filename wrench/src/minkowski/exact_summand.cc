#include "exact_summand.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <bit>
#include <cmath>

namespace actpoly::internal::minkowski {
namespace {

using Integer3 = std::array<mpz_class, 3>;

Integer3 Cross(const Integer3& a, const Integer3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

mpz_class Dot(const Integer3& a, const Integer3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/** A positive multiple of x_b − x_a: D_a N_b − D_b N_a. */
Integer3 Difference(const HomogeneousPoint& a, const HomogeneousPoint& b) {
  Integer3 d;
  for (int k = 0; k < 3; ++k) d[k] = a.D * b.N[k] - b.D * a.N[k];
  return d;
}

/** The nearest double, about, of n / d (d > 0): each to 53 bits, then divided. */
double Quotient(const mpz_class& n, const mpz_class& d) {
  long en = 0, ed = 0;
  const double mn = mpz_get_d_2exp(&en, n.get_mpz_t()), md = mpz_get_d_2exp(&ed, d.get_mpz_t());
  return mn == 0.0 ? 0.0 : std::ldexp(mn / md, static_cast<int>(en - ed));
}

/** Whether rows r, s, t meet in one point: its floating estimate clears
 * the rows' error bound, or the exact determinant is not zero. */
bool MeetInAPoint(const std::vector<Integer3>& rows, const Eigen::MatrixXd& A, int r, int s, int t) {
  const Eigen::Vector3d ar = A.row(r).transpose(), as = A.row(s).transpose(), at = A.row(t).transpose();
  const double det = ar.dot(as.cross(at));
  const double scale = A.row(r).norm() * A.row(s).norm() * A.row(t).norm();
  if (std::abs(det) > 1e-12 * scale) return true;
  return sgn(Dot(rows[r], Cross(rows[s], rows[t]))) != 0;
}

}  // namespace

int ExactSummand::FaceDimension(Mask m) const {
  if (std::has_single_bit(m)) return 0;
  for (const ExactFace& face : faces) {
    if (face.points == m) return face.dim;
  }
  return -1;
}

ExactSummand ExactSummandFaces(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  ExactSummand out;
  const int m = static_cast<int>(A.rows());
  if (A.cols() != 3 || m > 64) return out;
  // Each row a·x ≤ β as integers: the doubles scaled by a power of two.
  std::vector<Integer3> rows(m);
  std::vector<mpz_class> rhs(m);
  for (int r = 0; r < m; ++r) {
    std::array<mpq_class, 4> q{mpq_class(A(r, 0)), mpq_class(A(r, 1)), mpq_class(A(r, 2)), mpq_class(b[r])};
    mpz_class scale = 1;
    for (const mpq_class& x : q) mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), x.get_den_mpz_t());
    for (int k = 0; k < 3; ++k) rows[r][k] = q[k].get_num() * (scale / q[k].get_den());
    rhs[r] = q[3].get_num() * (scale / q[3].get_den());
  }
  // Vertices: the intersections of three rows that satisfy every row, by
  // Cramer's rule (x = N / D, D > 0); a point that floating point finds
  // clearly outside a row is not checked exactly.
  std::vector<Mask> tight;  // tight[v]: the rows through vertex v
  for (int r = 0; r < m; ++r) {
    for (int s = r + 1; s < m; ++s) {
      for (int t = s + 1; t < m; ++t) {
        if (!MeetInAPoint(rows, A, r, s, t)) continue;
        Eigen::Matrix3d M;
        M << A.row(r), A.row(s), A.row(t);
        const double float_det = M.determinant(), scale = A.row(r).norm() * A.row(s).norm() * A.row(t).norm();
        const Eigen::Vector3d guess = M.inverse() * Eigen::Vector3d(b[r], b[s], b[t]);
        const double slack = ((A * guess - b).array() / A.rowwise().norm().array()).maxCoeff();
        if (slack > 1e-6 * (1.0 + guess.norm())) continue;
        const Integer3 sr = Cross(rows[s], rows[t]), ts = Cross(rows[t], rows[r]), rs = Cross(rows[r], rows[s]);
        HomogeneousPoint x;
        x.D = Dot(rows[r], sr);
        for (int k = 0; k < 3; ++k) x.N[k] = rhs[r] * sr[k] + rhs[s] * ts[k] + rhs[t] * rs[k];
        if (sgn(x.D) < 0) {
          x.D = -x.D;
          for (mpz_class& c : x.N) c = -c;
        }
        // A row the floating point finds clearly below the point (the
        // point's system well conditioned) is not tight; the rest are
        // decided exactly: a·N − β D.
        const bool conditioned = std::abs(float_det) > 1e-6 * scale;
        Mask on = 0;
        bool inside = true;
        for (int q = 0; q < m && inside; ++q) {
          if (conditioned && A.row(q).dot(guess) - b[q] < -1e-6 * (1.0 + guess.norm()) * A.row(q).norm()) continue;
          const int side = sgn(Dot(rows[q], x.N) - rhs[q] * x.D);
          inside = side <= 0;
          on |= static_cast<Mask>(side == 0) << q;
        }
        if (!inside) continue;
        bool known = false;
        for (const HomogeneousPoint& v : out.exact) {
          const Integer3 d = Difference(v, x);
          known = known || (sgn(d[0]) == 0 && sgn(d[1]) == 0 && sgn(d[2]) == 0);
        }
        if (known) continue;
        if (out.exact.size() == 64) return out;
        out.exact.push_back(x);
        tight.push_back(on);
      }
    }
  }
  const int n = static_cast<int>(out.exact.size());
  out.points.resize(3, n);
  for (int v = 0; v < n; ++v) {
    for (int k = 0; k < 3; ++k) out.points(k, v) = Quotient(out.exact[v].N[k], out.exact[v].D);
  }
  out.all = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
  // Full dimension: four affinely independent vertices.
  std::array<int, 4> whole{0, -1, -1, -1};
  for (int v = 1; v < n && whole[3] < 0; ++v) {
    const Integer3 d = Difference(out.exact[0], out.exact[v]);
    if (whole[1] < 0) {
      whole[1] = v;
    } else if (whole[2] < 0) {
      const Integer3 c = Cross(Difference(out.exact[0], out.exact[whole[1]]), d);
      if (sgn(c[0]) != 0 || sgn(c[1]) != 0 || sgn(c[2]) != 0) whole[2] = v;
    } else {
      const Integer3 c =
          Cross(Difference(out.exact[0], out.exact[whole[1]]), Difference(out.exact[0], out.exact[whole[2]]));
      if (sgn(Dot(c, d)) != 0) whole[3] = v;
    }
  }
  if (n == 0 || whole[3] < 0) return out;
  // A row's face is the vertices on it: a 2-face when there are three or
  // more (vertices of a polygon, no three on a line).
  for (int r = 0; r < m; ++r) {
    Mask face = 0;
    std::array<int, 4> span{};
    int count = 0;
    for (int v = 0; v < n; ++v) {
      if (!((tight[v] >> r) & 1)) continue;
      face |= Mask{1} << v;
      if (count < 3) span[count] = v;
      ++count;
    }
    if (count >= 3 && out.FaceDimension(face) < 0) out.faces.push_back({face, 2, span});
  }
  // Edges: two vertices alone on the face of the rows through both.
  for (int u = 0; u < n; ++u) {
    for (int v = u + 1; v < n; ++v) {
      const Mask common = tight[u] & tight[v];
      if (common == 0) continue;
      Mask face = 0;
      for (int w = 0; w < n; ++w) face |= static_cast<Mask>((tight[w] & common) == common) << w;
      if (face == ((Mask{1} << u) | (Mask{1} << v))) out.faces.push_back({face, 1, {u, v}});
    }
  }
  out.faces.push_back({out.all, 3, whole});
  out.full = true;
  return out;
}

}  // namespace actpoly::internal::minkowski
