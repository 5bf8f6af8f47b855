#include <cmath>

#include "facet_walk.h"

namespace actpoly::internal::minkowski {

bool FacetWalk::DegenerateRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges) {
  // Keyed without the summands whose face is one point: the face is then a
  // translate of every face with the same others, and so are its ridges,
  // which keep those points.
  FaceKey points, global = ToGlobal(S);
  for (int i = 0; i < L_; ++i) {
    if (std::has_single_bit(S.masks[i])) points.masks[i] = S.masks[i], global.masks[i] = 0;
  }
  if (const auto known = memo_->find(global); known != memo_->end()) {
    for (const KnownRidge& ridge : known->second) {
      Vec6 r = Vec6::Zero();
      r.head(k_) = to_top_.transpose() * ridge.normal.head(to_top_.rows());
      FaceKey face = ToLocal(ridge.face);
      for (int i = 0; i < L_; ++i) face.masks[i] |= points.masks[i];
      ridges.push_back({face, r.normalized()});
    }
    return true;
  }
  const size_t first = ridges.size();
  if (!EnumeratedRidges(S, u, ridges)) return false;
  std::vector<KnownRidge> known;
  for (size_t q = first; q < ridges.size(); ++q) {
    Vec6 top = Vec6::Zero();
    top.head(to_top_.rows()) = to_top_ * ridges[q].normal.head(k_);
    FaceKey face = ToGlobal(ridges[q].face);
    for (int i = 0; i < L_; ++i) face.masks[i] = points.masks[i] ? 0 : face.masks[i];
    known.push_back({face, top});
  }
  memo_->emplace(global, std::move(known));
  return true;
}

bool FacetWalk::EnumeratedRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges) {
  // The faces of dimension ≥ 1 of each S_i (a point adds no direction),
  // and how many directions the summands from i on can add at most.
  std::array<std::vector<LegFace*>, kMaxSummands>& choices = tables_.ridge_choices;  // deque elements: they stay put
  std::array<int, kMaxSummands + 1> room{};
  for (int i = L_ - 1; i >= 0; --i) {
    std::vector<LegFace*>& faces = choices[i];
    faces.clear();
    LegFace& whole = Face(i, S.masks[i]);
    if (whole.dim > 0) faces.push_back(&whole);
    for (size_t next = 0; next < faces.size(); ++next) {
      if (faces[next]->dim < 2) continue;
      for (Mask T : FaceFacets(i, *faces[next])) {
        LegFace* sub = &Face(i, T);
        if (std::find(faces.begin(), faces.end(), sub) == faces.end()) faces.push_back(sub);
      }
    }
    room[i] = room[i + 1] + whole.dim;
  }
  // The ridges found, numbered by face (the first choice's normal, or an
  // exact one's), with whether that choice was exactly the ridge's faces
  // (else its normal is snapped to them).
  InternTable<FaceKey, FaceKeyHash>& seen = tables_.ridge_seen;
  std::vector<Ridge>& found = tables_.ridge_found;
  std::vector<bool>& exact = tables_.ridge_exact;
  seen.Clear();
  found.clear();
  exact.clear();
  std::array<const LegFace*, kMaxSummands> chosen{};
  // In all 6 coordinates (zero from k on), so that the leaf's loops have
  // a fixed length.
  SpanCounter span(6, kRelativeRankTolerance);
  span.Add(u);
  // The normals found, by a hash of their truncation to multiples of 2⁻³⁰:
  // a ridge whose faces are not independent is found again from every
  // basis among its faces, and a choice that gives its normal again (to
  // 10⁻¹²) stops there.
  HashSlots& by_normal = tables_.ridge_normals;
  by_normal.Clear();
  auto normal_hash = [](const Vec6& r) {
    std::uint64_t h = 0;
    for (int d = 0; d < 6; ++d) {
      h = h * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(static_cast<std::int64_t>(r[d] * 0x1p30));
    }
    return FaceKeyHash::Mix(h);
  };
  auto known = [&](const Vec6& r) {
    bool again = false;
    by_normal.Probe(normal_hash(r), [&](int id) {
      again = (found[id].normal - r).lpNorm<Eigen::Infinity>() <= 1e-12;
      return again;
    });
    return again;
  };
  // At k − 1 dimensions spanned: the choice's normal and what it picks.
  auto leaf = [&](int used) {
    // The unit vector e_j with the longest part off the span (of
    // squared length ≥ 1/k) leaves r, normal to the span.
    Vec6 off = Vec6::Ones();
    for (int q = 0; q < k_ - 1; ++q) off -= Eigen::Map<const Vec6>(span.basis_vector(q)).cwiseAbs2();
    const int axis = static_cast<int>(std::max_element(off.data(), off.data() + k_) - off.data());
    Vec6 r = Vec6::Unit(axis);
    for (int q = 0; q < k_ - 1; ++q) {
      const Eigen::Map<const Vec6> b(span.basis_vector(q));
      r -= b[axis] * b;
    }
    r.normalize();
    // Heights along r; the chosen summands first, as most choices fail on
    // one of them: G_i lies on the face r (up) or −r (down) picks.
    double h[kMaxSummands][kMaxSummandVertices];
    std::array<double, kMaxSummands> best, worst;
    auto heights = [&](int i) {
      best[i] = -INFINITY, worst[i] = INFINITY;
      for (Mask m = S.masks[i]; m; m &= m - 1) {
        const int j = std::countr_zero(m);
        h[i][j] = W_[i].col(j).dot(r);
        best[i] = std::max(best[i], h[i][j]);
        worst[i] = std::min(worst[i], h[i][j]);
      }
    };
    bool up = true, down = true;
    for (int i = 0; i < used; ++i) {
      if (!chosen[i]) continue;
      heights(i);
      double low = INFINITY, high = -INFINITY;
      for (Mask m = chosen[i]->mask; m; m &= m - 1) {
        low = std::min(low, h[i][std::countr_zero(m)]);
        high = std::max(high, h[i][std::countr_zero(m)]);
      }
      up = up && low >= best[i] - tol_[i];
      down = down && high <= worst[i] + tol_[i];
      if (!up && !down) return;
    }
    up = up && !known(r);
    down = down && !known(-r);
    if (!up && !down) return;
    for (int i = 0; i < L_; ++i) {
      if (i >= used || !chosen[i]) heights(i);
    }
    for (const double sign : {1.0, -1.0}) {
      if (!(sign > 0 ? up : down)) continue;
      // The ridge's faces; exact when they are the chosen faces, and the
      // others single points.
      FaceKey face;
      bool is_exact = true;
      for (int i = 0; i < L_; ++i) {
        const double floor = sign * (sign > 0 ? best[i] : worst[i]) - tol_[i];
        for (Mask m = S.masks[i]; m; m &= m - 1) {
          const int j = std::countr_zero(m);
          face.masks[i] |= static_cast<Mask>(sign * h[i][j] >= floor) << j;
        }
        is_exact =
            is_exact && (i < used && chosen[i] ? face.masks[i] == chosen[i]->mask : std::has_single_bit(face.masks[i]));
      }
      const auto [id, inserted] = seen.Insert(face);
      if (inserted) {
        found.push_back({face, sign * r});
        exact.push_back(is_exact);
        by_normal.Put(normal_hash(sign * r), id);
      } else if (is_exact && !exact[id]) {
        found[id].normal = sign * r;
        exact[id] = true;
      }
    }
  };
  auto choose = [&](auto& self, int i) -> void {
    const int rank = span.rank();
    if (rank == k_ - 1) return leaf(i);
    const int need = k_ - 1 - rank;
    if (room[i] < need) return;
    chosen[i] = nullptr;
    if (room[i + 1] >= need) self(self, i + 1);
    for (const LegFace* face : choices[i]) {
      // The summands after i must be able to add what this face leaves.
      if (face->dim > need || face->dim + room[i + 1] < need) continue;
      bool independent = true;
      for (int t = 1; t <= face->dim && independent; ++t) {
        independent = span.Add(Vec6(W_[i].col(face->span[t]) - W_[i].col(face->span[0])));
      }
      if (independent) {
        chosen[i] = face;
        self(self, i + 1);
      }
      span.Truncate(rank);
    }
    chosen[i] = nullptr;
  };
  choose(choose, 0);
  for (size_t c = 0; c < found.size(); ++c) {
    Ridge& ridge = found[c];
    if (!exact[c]) {
      SpanCounter own(k_, kRelativeRankTolerance);
      own.Add(u);
      AddDirections(ridge.face, own);
      if (own.rank() != k_ - 1) return Fail("a ridge found in a degenerate facet does not have one dimension less");
      for (int q = 0; q < k_ - 1; ++q) {
        const Vec6 e = Vector(own, q, k_);
        ridge.normal -= ridge.normal.dot(e) * e;
      }
      ridge.normal.normalize();
    }
    ridges.push_back(ridge);
  }
  return true;
}

}  // namespace actpoly::internal::minkowski
