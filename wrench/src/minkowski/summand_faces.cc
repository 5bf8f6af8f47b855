#include "summand_faces.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "actpoly/geometry/tolerances.h"

namespace actpoly::internal::minkowski {
namespace {

// adjacent[v] = vertex v's neighbours in the edge graph: w is one iff the
// facets containing both meet in exactly {v, w}.
void Adjacency(const std::vector<Mask>& facets, int n, std::vector<Mask>& adjacent) {
  const Mask all = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
  adjacent.assign(n, 0);
  for (int v = 0; v < n; ++v) {
    for (int w = v + 1; w < n; ++w) {
      const Mask pair = (Mask{1} << v) | (Mask{1} << w);
      Mask common = all;
      for (Mask facet : facets) {
        if ((facet & pair) == pair) common &= facet;
      }
      if (common == pair) adjacent[v] |= Mask{1} << w, adjacent[w] |= Mask{1} << v;
    }
  }
}

}  // namespace

void SummandFaces::Prepare(const std::vector<Mask>& facets, int dimension, const std::vector<int>* global) {
  const int n = num_points();
  dimension_ = dimension;
  facets_ = facets;
  tol_ = kRelativeIncidenceTolerance * std::max(n > 0 ? Extent() : 0.0, 1e-300);
  face_ids_.Clear();
  Adjacency(facets_, n, adjacent_);
  if (global) {
    global_ = *global;
  } else {
    global_.resize(n);
    std::iota(global_.begin(), global_.end(), 0);
  }
}

SummandFace& SummandFaces::NewFace(Mask m) {
  const int id = face_ids_.Insert(m).first;
  if (static_cast<size_t>(id) == faces_.size()) faces_.emplace_back();
  // In a slot an earlier walk may have used.
  SummandFace& face = faces_[id];
  face.mask = m;
  face.dim = 0;
  face.facets_known = false;
  face.facets.clear();
  face.span[0] = std::countr_zero(m);
  SpanCounter span(dimension_, kRelativeRankTolerance);
  for (Mask rest = m & (m - 1); rest && face.dim < 3; rest &= rest - 1) {
    const int j = std::countr_zero(rest);
    const Vec6 d = points_.col(j) - points_.col(face.span[0]);
    if (span.Add(d)) face.span[++face.dim] = j;
  }
  return face;
}

const std::vector<Mask>& SummandFaces::FaceFacets(SummandFace& face) {
  // `face` is a deque element: it stays put as faces are added.
  const Mask m = face.mask;
  if (!face.facets_known) {
    for (Mask facet : facets_) {
      const Mask sub = m & facet;
      if (sub == m || sub == 0 || Face(sub).dim != face.dim - 1) continue;
      if (std::find(face.facets.begin(), face.facets.end(), sub) == face.facets.end()) face.facets.push_back(sub);
    }
    face.facets_known = true;
  }
  return face.facets;
}

Mask SummandFaces::Support(const Vec6& u, double* value) const {
  double h[kMaxSummandVertices];
  double best = -INFINITY;
  for (Eigen::Index j = 0; j < points_.cols(); ++j) {
    h[j] = points_.col(j).dot(u);
    best = std::max(best, h[j]);
  }
  Mask m = 0;
  const double floor = best - tol_;
  for (Eigen::Index j = 0; j < points_.cols(); ++j) m |= static_cast<Mask>(h[j] >= floor) << j;
  *value = best;
  return m;
}

Mask SummandFaces::Closure(Mask m) const {
  const int n = num_points();
  Mask face = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
  for (Mask facet : facets_) {
    const Mask skip = Mask{0} - static_cast<Mask>((facet & m) != m);  // all ones: the facet misses a vertex
    face &= facet | skip;
  }
  return face;
}

FaceKey SummandSet::Support(const Vec6& u, double* value) const {
  FaceKey key;
  double total = 0.0;
  for (int i = 0; i < count_; ++i) {
    double best = 0.0;
    key.masks[i] = summands_[i].Support(u, &best);
    total += best;
  }
  if (value) *value = total;
  return key;
}

void SummandSet::AddDirections(const FaceKey& S, SpanCounter& span) {
  for (int i = 0; i < count_; ++i) {
    const SummandFace& face = summands_[i].Face(S.masks[i]);
    for (int t = 1; t <= face.dim; ++t) span.Add(summands_[i].Direction(face, t));
  }
}

Columns6 SummandSet::Directions(const SummandFacePointers& faces, int extra) const {
  int dims = 0;
  for (int i = 0; i < count_; ++i) dims += faces[i]->dim;
  Columns6 M(6, dims + extra);
  for (int i = 0, column = 0; i < count_; ++i) {
    for (int t = 1; t <= faces[i]->dim; ++t) M.col(column++) = summands_[i].Direction(*faces[i], t);
  }
  return M;
}

FaceKey SummandSet::ToGlobal(const FaceKey& S) const {
  FaceKey key;
  for (int i = 0; i < count_; ++i) {
    const std::vector<int>& global = summands_[i].global();
    for (Mask m = S.masks[i]; m; m &= m - 1) key.masks[i] |= Mask{1} << global[std::countr_zero(m)];
  }
  return key;
}

FaceKey SummandSet::ToLocal(const FaceKey& global) const {
  FaceKey key;
  for (int i = 0; i < count_; ++i) {
    const std::vector<int>& numbers = summands_[i].global();
    for (size_t local = 0; local < numbers.size(); ++local) {
      key.masks[i] |= ((global.masks[i] >> numbers[local]) & 1) << local;
    }
  }
  return key;
}

std::vector<VertexKey> SummandSet::MemberKeys(const FaceKey& S) const {
  std::vector<VertexKey> keys(1, VertexKey{});
  for (int i = 0; i < count_; ++i) {
    std::vector<VertexKey> next;
    for (const VertexKey& key : keys) {
      for (Mask m = S.masks[i]; m; m &= m - 1) {
        VertexKey extended = key;
        extended[i] = static_cast<std::uint8_t>(std::countr_zero(m));
        next.push_back(extended);
      }
    }
    keys = std::move(next);
  }
  return keys;
}

double SummandSet::Extent() const {
  double extent = 0.0;
  for (int i = 0; i < count_; ++i) extent += summands_[i].Extent();
  return extent;
}

}  // namespace actpoly::internal::minkowski
