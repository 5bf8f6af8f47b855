#include "ridge_enumerator.h"

#include <algorithm>
#include <cmath>

#include "actpoly/geometry/tolerances.h"
#include "linear_hull.h"

namespace actpoly::internal::minkowski {
namespace {

std::uint64_t NormalHash(const Vec6& r) {
  std::uint64_t h = 0;
  for (int d = 0; d < 6; ++d) {
    h = h * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(static_cast<std::int64_t>(r[d] * 0x1p30));
  }
  return FaceKeyHash::Mix(h);
}

}  // namespace

bool RidgeEnumerator::Enumerate(SummandSet& summands, int dimension, const FaceKey& S, const Vec6& u,
                                std::vector<Ridge>& ridges, std::string* why) {
  summands_ = &summands;
  facet_ = &S;
  dimension_ = dimension;
  Choices(summands, S);
  seen_.Clear();
  found_.clear();
  exact_.clear();
  by_normal_.Clear();
  span_.Reset();
  span_.Add(u);
  Choose(0);
  for (size_t c = 0; c < found_.size(); ++c) {
    Ridge& ridge = found_[c];
    if (!exact_[c]) {
      SpanCounter own(dimension, kRelativeRankTolerance);
      own.Add(u);
      summands.AddDirections(ridge.face, own);
      if (own.rank() != dimension - 1) {
        *why = "a ridge found in a degenerate facet does not have one dimension less";
        return false;
      }
      for (int q = 0; q < dimension - 1; ++q) {
        const Vec6 e = BasisVector(own, q, dimension);
        ridge.normal -= ridge.normal.dot(e) * e;
      }
      ridge.normal.normalize();
    }
    ridges.push_back(ridge);
  }
  return true;
}

void RidgeEnumerator::Choices(SummandSet& summands, const FaceKey& S) {
  room_[summands.size()] = 0;
  for (int i = summands.size() - 1; i >= 0; --i) {
    std::vector<SummandFace*>& faces = choices_[i];
    faces.clear();
    SummandFace& whole = summands[i].Face(S.masks[i]);
    if (whole.dim > 0) faces.push_back(&whole);
    for (size_t next = 0; next < faces.size(); ++next) {
      if (faces[next]->dim < 2) continue;
      for (Mask T : summands[i].FaceFacets(*faces[next])) {
        SummandFace* sub = &summands[i].Face(T);
        if (std::find(faces.begin(), faces.end(), sub) == faces.end()) faces.push_back(sub);
      }
    }
    room_[i] = room_[i + 1] + whole.dim;
  }
}

void RidgeEnumerator::Choose(int i) {
  const int rank = span_.rank();
  if (rank == dimension_ - 1) return Leaf(i);
  const int need = dimension_ - 1 - rank;
  if (room_[i] < need) return;
  chosen_[i] = nullptr;
  if (room_[i + 1] >= need) Choose(i + 1);
  const SummandFaces& summand = (*summands_)[i];
  for (const SummandFace* face : choices_[i]) {
    // The summands after i must be able to add what this face leaves.
    if (face->dim > need || face->dim + room_[i + 1] < need) continue;
    bool independent = true;
    for (int t = 1; t <= face->dim && independent; ++t) independent = span_.Add(summand.Direction(*face, t));
    if (independent) {
      chosen_[i] = face;
      Choose(i + 1);
    }
    span_.Truncate(rank);
  }
  chosen_[i] = nullptr;
}

bool RidgeEnumerator::Known(const Vec6& r) const {
  bool again = false;
  by_normal_.Probe(NormalHash(r), [&](int id) {
    again = (found_[id].normal - r).lpNorm<Eigen::Infinity>() <= 1e-12;
    return again;
  });
  return again;
}

void RidgeEnumerator::Leaf(int used) {
  const SummandSet& summands = *summands_;
  const FaceKey& S = *facet_;
  const int k = dimension_;
  // The unit vector e_j with the longest part off the span (of squared
  // length ≥ 1/k) leaves r, normal to the span.
  Vec6 off = Vec6::Ones();
  for (int q = 0; q < k - 1; ++q) off -= Eigen::Map<const Vec6>(span_.basis_vector(q)).cwiseAbs2();
  const int axis = static_cast<int>(std::max_element(off.data(), off.data() + k) - off.data());
  Vec6 r = Vec6::Unit(axis);
  for (int q = 0; q < k - 1; ++q) {
    const Eigen::Map<const Vec6> b(span_.basis_vector(q));
    r -= b[axis] * b;
  }
  r.normalize();
  // Heights along r; the chosen summands first, as most choices fail on one
  // of them: G_i lies on the face r (up) or −r (down) picks.
  double h[kMaxSummands][kMaxSummandVertices];
  std::array<double, kMaxSummands> best, worst;
  auto heights = [&](int i) {
    best[i] = -INFINITY, worst[i] = INFINITY;
    const Points6& W = summands[i].points();
    for (Mask m = S.masks[i]; m; m &= m - 1) {
      const int j = std::countr_zero(m);
      h[i][j] = W.col(j).dot(r);
      best[i] = std::max(best[i], h[i][j]);
      worst[i] = std::min(worst[i], h[i][j]);
    }
  };
  bool up = true, down = true;
  for (int i = 0; i < used; ++i) {
    if (!chosen_[i]) continue;
    heights(i);
    double low = INFINITY, high = -INFINITY;
    for (Mask m = chosen_[i]->mask; m; m &= m - 1) {
      low = std::min(low, h[i][std::countr_zero(m)]);
      high = std::max(high, h[i][std::countr_zero(m)]);
    }
    up = up && low >= best[i] - summands[i].tol();
    down = down && high <= worst[i] + summands[i].tol();
    if (!up && !down) return;
  }
  up = up && !Known(r);
  down = down && !Known(-r);
  if (!up && !down) return;
  for (int i = 0; i < summands.size(); ++i) {
    if (i >= used || !chosen_[i]) heights(i);
  }
  for (const double sign : {1.0, -1.0}) {
    if (!(sign > 0 ? up : down)) continue;
    // The ridge's faces; exact when they are the chosen faces, and the
    // others single points.
    FaceKey face;
    bool is_exact = true;
    for (int i = 0; i < summands.size(); ++i) {
      const double floor = sign * (sign > 0 ? best[i] : worst[i]) - summands[i].tol();
      for (Mask m = S.masks[i]; m; m &= m - 1) {
        const int j = std::countr_zero(m);
        face.masks[i] |= static_cast<Mask>(sign * h[i][j] >= floor) << j;
      }
      is_exact = is_exact &&
                 (i < used && chosen_[i] ? face.masks[i] == chosen_[i]->mask : std::has_single_bit(face.masks[i]));
    }
    const auto [id, inserted] = seen_.Insert(face);
    if (inserted) {
      found_.push_back({face, sign * r});
      exact_.push_back(is_exact);
      by_normal_.Put(NormalHash(sign * r), id);
    } else if (is_exact && !exact_[id]) {
      found_[id].normal = sign * r;
      exact_[id] = true;
    }
  }
}

}  // namespace actpoly::internal::minkowski
