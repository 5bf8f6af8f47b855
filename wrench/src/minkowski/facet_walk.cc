#include "facet_walk.h"

#include <cmath>
#include <numeric>
#include <unordered_set>

#include "actpoly/geometry/internal/select.h"

namespace actpoly::internal::minkowski {

WalkTables& WalkWorkspace::At(int depth) {
  ACTPOLY_DEMAND(depth >= 0 && depth < static_cast<int>(depths_.size()));
  WalkTables& tables = depths_[depth];
  tables.faces.Clear();
  tables.normals.clear();
  tables.values.clear();
  tables.ridge_slots.Clear();
  tables.sides.clear();
  tables.first_ridge.clear();
  tables.ridge_of.clear();
  tables.degenerate_of.clear();
  tables.facet_faces.clear();
  tables.degenerate_count = 0;
  return tables;
}

FacetWalk::FacetWalk(WalkWorkspace& workspace, const std::vector<PointSummand>& summands,
                     std::shared_ptr<FaceMemo> memo, const std::vector<std::vector<int>>* global, const Basis6& to_top,
                     int depth)
    : workspace_(workspace),
      tables_(workspace.At(depth)),
      depth_(depth),
      memo_(memo ? std::move(memo) : std::make_shared<FaceMemo>()) {
  L_ = static_cast<int>(summands.size());
  for (auto* state : {&leg_facets_, &adjacent_}) state->resize(L_);
  W_.resize(L_);
  tol_.resize(L_);
  leg_face_ids_.resize(L_);
  leg_faces_.resize(L_);
  global_.resize(L_);
  const Eigen::Index d = summands.front().points.rows();
  offset_ = Point6::Zero(d);
  std::array<Point6, kMaxSummands> centroids;
  Eigen::Index columns = 0;
  for (int i = 0; i < L_; ++i) {
    const Eigen::Index n = summands[i].points.cols();
    if (global) {
      global_[i] = (*global)[i];
    } else {
      global_[i].resize(n);
      std::iota(global_[i].begin(), global_[i].end(), 0);
    }
    centroids[i] = summands[i].points.rowwise().mean();
    offset_ += centroids[i];
    columns += n;
    leg_facets_[i] = summands[i].facets;
  }
  if (to_top.size() == 0) {
    Eigen::MatrixXd directions(d, columns);
    for (int i = 0, first = 0; i < L_; first += static_cast<int>(summands[i].points.cols()), ++i) {
      directions.middleCols(first, summands[i].points.cols()) = summands[i].points.colwise() - centroids[i];
    }
    const SpanBasis hull = Span(directions, static_cast<int>(d));
    k_ = hull.rank;
    basis_ = hull.Q.leftCols(k_);
    complement_ = hull.Q.rightCols(d - k_);
    to_top_ = basis_;
  } else {
    // A sub-walk's summands are given in their facet's own coordinates,
    // which they span.
    k_ = static_cast<int>(d);
    basis_ = Basis6::Identity(d, d);
    complement_.resize(d, 0);
    to_top_ = to_top;
  }
  for (int i = 0; i < L_; ++i) {
    const int n = static_cast<int>(summands[i].points.cols());
    W_[i].setZero(6, n);
    W_[i].topRows(k_) = basis_.transpose() * (summands[i].points.colwise() - centroids[i]);
    const double extent = W_[i].colwise().norm().maxCoeff();
    tol_[i] = kRelativeIncidenceTolerance * std::max(extent, 1e-300);
    leg_face_ids_[i].Clear();
    Adjacency(leg_facets_[i], n, adjacent_[i]);
  }
}

bool FacetWalk::Walk() {
  if (k_ == 0) return true;
  Vec6 u = StartDirection();
  if (k_ == 1) {
    AddFacet(u, Support(u));
    AddFacet(-u, Support(-u));
    return true;
  }
  if (!LiftToFacet(u)) return Fail("could not reach a first facet");
  if (AddFacet(u, Support(u)) < 0) return broken_ ? false : Fail("could not reach a first facet");
  // Facets are walked in the order they are found. A ridge is crossed
  // only while the facet on its other side is not found: a found facet's
  // ridges are in the ridge table from the moment it is found.
  std::vector<Ridge>& ridges = tables_.ridges;
  for (int f = 0; f < num_facets(); ++f) {
    FacetFrame frame(f);
    ridges.clear();
    if (!Ridges(frame, ridges, false, true)) return false;
    for (Ridge& ridge : ridges) {
      if (Cross(frame, ridge) < 0) return false;
    }
  }
  return true;
}

int FacetWalk::Cross(FacetFrame& frame, Ridge& ridge) {
  const int f = frame.f;
  if (!RidgeNormal(frame, ridge)) return -1;
  FaceKey reached;
  const Vec6 next = Rotate(tables_.normals[f], ridge.normal, ridge.face, &reached);
  if (next.isZero()) {
    Fail("a ridge has no neighbouring facet");
    return -1;
  }
  int g = tables_.faces.Find(reached);
  // A new facet is usually the face reached; AddFacet keys it by its own
  // support query, so a wrong guess cannot make a wrong facet.
  if (g < 0) g = AddFacet(next, reached);
  if (!broken_ && (g < 0 || g == f)) {
    const FaceKey neighbour = Support(next);
    g = tables_.faces.Find(neighbour);
    if (g < 0) g = AddFacet(next, neighbour);
  }
  if (broken_) return -1;
  if (g < 0) {
    Fail("a rotation did not land on a facet");
    return -1;
  }
  Join(ridge, f, g);
  return g;
}

int FacetWalk::RidgeNumber(const FaceKey& R, std::uint64_t sum) const {
  int found = -1;
  tables_.ridge_slots.Probe(FaceKeyHash::Mix(sum), [&](int id) {
    const FaceKey& K = tables_.faces.key(tables_.sides[id][0]);
    Mask outside = 0;  // over every mask, unused ones zero: no branch
    for (int i = 0; i < kMaxSummands; ++i) outside |= R.masks[i] & ~K.masks[i];
    if (outside != 0) return false;
    found = id;
    return true;
  });
  return found;
}

int FacetWalk::Side(const FaceKey& R, std::uint64_t sum, int f) {
  const int id = RidgeNumber(R, sum);
  if (id < 0) {
    tables_.ridge_slots.Put(FaceKeyHash::Mix(sum), static_cast<int>(tables_.sides.size()));
    tables_.sides.push_back({f, -1});
    return static_cast<int>(tables_.sides.size()) - 1;
  }
  if (std::array<int, 2>& on = tables_.sides[id]; on[0] != f && on[1] < 0) on[1] = f;
  return id;
}

bool FacetWalk::FacetVertexKeys(int f, std::vector<VertexKey>& keys) {
  const FaceKey& S = tables_.faces.key(f);
  if (FaceDimensionSum(S) == k_ - 1) {
    keys = MemberKeys(S);
    return true;
  }
  const std::vector<std::vector<int>>& members = tables_.sub_members;
  FacetWalk sub = SubWalk(S, (1u << L_) - 1, FaceBasis(S));
  if (!sub.Walk()) return Fail(sub.message());
  std::vector<VertexKey> sub_keys;
  if (!sub.AllVertexKeys(sub_keys)) return Fail(sub.message());
  keys.clear();
  for (const VertexKey& sub_key : sub_keys) {
    VertexKey key{};
    for (int i = 0; i < L_; ++i) key[i] = static_cast<std::uint8_t>(members[i][sub_key[i]]);
    keys.push_back(key);
  }
  return true;
}

bool FacetWalk::AllVertexKeys(std::vector<VertexKey>& keys) {
  keys.clear();
  if (k_ == 0) {
    keys.push_back(VertexKey{});
    return true;
  }
  std::unordered_set<VertexKey, VertexKeyHash> seen;
  std::vector<VertexKey> on_facet;
  for (int f = 0; f < num_facets(); ++f) {
    if (!FacetVertexKeys(f, on_facet)) return false;
    for (const VertexKey& key : on_facet) {
      if (seen.insert(key).second) keys.push_back(key);
    }
  }
  return true;
}

void FacetWalk::Adjacency(const std::vector<Mask>& facets, int n, std::vector<Mask>& adjacent) {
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

LegFace& FacetWalk::NewFace(int i, Mask m) {
  const int id = leg_face_ids_[i].Insert(m).first;
  if (static_cast<size_t>(id) == leg_faces_[i].size()) leg_faces_[i].emplace_back();
  // In a slot an earlier walk may have used.
  LegFace& face = leg_faces_[i][id];
  face.mask = m;
  face.dim = 0;
  face.facets_known = false;
  face.facets.clear();
  face.span[0] = std::countr_zero(m);
  SpanCounter span(k_, kRelativeRankTolerance);
  for (Mask rest = m & (m - 1); rest && face.dim < 3; rest &= rest - 1) {
    const int j = std::countr_zero(rest);
    const Vec6 d = W_[i].col(j) - W_[i].col(face.span[0]);
    if (span.Add(d)) face.span[++face.dim] = j;
  }
  return face;
}

const std::vector<Mask>& FacetWalk::FaceFacets(int i, LegFace& face) {
  // `face` is a deque element: it stays put as faces are added.
  const Mask m = face.mask;
  if (!face.facets_known) {
    for (Mask facet : leg_facets_[i]) {
      const Mask sub = m & facet;
      if (sub == m || sub == 0 || Face(i, sub).dim != face.dim - 1) continue;
      if (std::find(face.facets.begin(), face.facets.end(), sub) == face.facets.end()) face.facets.push_back(sub);
    }
    face.facets_known = true;
  }
  return face.facets;
}

Mask FacetWalk::LegSupport(int i, const Vec6& u, double* value) const {
  const Points6& W = W_[i];
  double h[kMaxSummandVertices];
  double best = -INFINITY;
  for (Eigen::Index j = 0; j < W.cols(); ++j) {
    h[j] = W.col(j).dot(u);
    best = std::max(best, h[j]);
  }
  Mask m = 0;
  const double floor = best - tol_[i];
  for (Eigen::Index j = 0; j < W.cols(); ++j) m |= static_cast<Mask>(h[j] >= floor) << j;
  *value = best;
  return m;
}

FaceKey FacetWalk::Support(const Vec6& u, double* value) const {
  FaceKey key;
  double total = 0.0;
  for (int i = 0; i < L_; ++i) {
    double best = 0.0;
    key.masks[i] = LegSupport(i, u, &best);
    total += best;
  }
  if (value) *value = total;
  return key;
}

void FacetWalk::AddDirections(const FaceKey& S, SpanCounter& span, int skip_leg, Mask replacement) {
  for (int i = 0; i < L_; ++i) {
    const LegFace& face = Face(i, i == skip_leg ? replacement : S.masks[i]);
    for (int t = 1; t <= face.dim; ++t) {
      const Vec6 d = W_[i].col(face.span[t]) - W_[i].col(face.span[0]);
      span.Add(d);
    }
  }
}

Mask FacetWalk::Closure(int i, Mask m) const {
  const int n = static_cast<int>(W_[i].cols());
  Mask face = n == 64 ? ~Mask{0} : (Mask{1} << n) - 1;
  for (Mask facet : leg_facets_[i]) {
    const Mask skip = Mask{0} - static_cast<Mask>((facet & m) != m);  // all ones: the facet misses a vertex
    face &= facet | skip;
  }
  return face;
}

Vec6 FacetWalk::Rotate(const Vec6& u, const Vec6& r, const FaceKey& S, FaceKey* reached) const {
  struct Candidate {
    double a, b;
    int leg, vertex;
  };
  std::array<Candidate, kMaxSummands * kMaxSummandVertices> seen;
  int count = 0;
  double best_a = 0.0, best_b = 0.0;  // best_a = 0: no candidate yet
  for (int i = 0; i < L_; ++i) {
    const Points6& W = W_[i];
    const int on = std::countr_zero(S.masks[i]);
    const double top_u = W.col(on).dot(u), top_r = W.col(on).dot(r);
    Mask candidates = 0;
    for (Mask m = S.masks[i]; m; m &= m - 1) candidates |= adjacent_[i][std::countr_zero(m)];
    for (candidates &= ~S.masks[i]; candidates; candidates &= candidates - 1) {
      const int j = std::countr_zero(candidates);
      const double a = W.col(j).dot(u) - top_u, b = W.col(j).dot(r) - top_r;
      // A vertex with a ≥ 0 is on S within tolerance and cannot be the
      // first tie; else b/(−a) > best_b/(−best_a), without dividing (both
      // −a > 0). Selects, not branches: which vertex wins is unpredictable.
      const bool better = (a < 0.0) & ((best_a == 0.0) | (b * -best_a > best_b * -a));
      best_a = internal::Select(better, a, best_a);
      best_b = internal::Select(better, b, best_b);
      seen[count++] = {a, b, i, j};
    }
  }
  if (best_a == 0.0) return Vec6::Zero();
  const Vec6 next = best_b * u - best_a * r;
  const double length = next.norm();
  if (reached) {
    // Candidate j's value at the new direction, relative to S_i's, is
    // (best_b a − best_a b) / length; it is on the face within tolerance.
    *reached = S;
    for (int c = 0; c < count; ++c) {
      const Candidate& x = seen[c];
      const bool tight = best_b * x.a - best_a * x.b >= -tol_[x.leg] * length;
      reached->masks[x.leg] |= static_cast<Mask>(tight) << x.vertex;
    }
    for (int i = 0; i < L_; ++i) {
      if (reached->masks[i] != S.masks[i]) reached->masks[i] = Closure(i, reached->masks[i]);
    }
  }
  return next / length;
}

bool FacetWalk::LiftToFacet(Vec6& u) {
  for (int step = 0; step < k_; ++step) {
    const FaceKey S = Support(u);
    SpanCounter span(k_, kRelativeRankTolerance);
    span.Add(u);
    AddDirections(S, span);
    if (span.rank() == k_) break;
    const int free = span.rank();
    span.CompleteBasis();
    const Vec6 r = Vector(span, free, k_);
    Vec6 next = Rotate(u, r, S);
    if (next.isZero()) next = Rotate(u, -r, S);
    if (next.isZero()) return false;
    u = next;
  }
  return true;
}

bool FacetWalk::Ridges(FacetFrame& frame, std::vector<Ridge>& ridges, bool with_normals, bool open_only) {
  const int f = frame.f;
  const int* number = tables_.ridge_of.data() + tables_.first_ridge[f];
  auto open = [&] { return !open_only || tables_.sides[*number++][1] < 0; };
  if (tables_.degenerate_of[f] >= 0) {
    for (const Ridge& ridge : tables_.degenerate_ridges[tables_.degenerate_of[f]]) {
      if (open()) ridges.push_back(ridge);
    }
    return true;
  }
  std::array<LegFace*, kMaxSummands>& faces = frame.faces;
  faces = tables_.facet_faces[f];
  ForEachProductRidge(tables_.faces.key(f), faces, [&](const FaceKey& R, std::uint64_t sum, int i) {
    if (open()) ridges.push_back(Ridge{R, Vec6::Zero(), i, sum});
  });
  if (with_normals) {
    for (Ridge& ridge : ridges) {
      if (!RidgeNormal(frame, ridge)) return false;
    }
  }
  return true;
}

bool FacetWalk::RidgeNormal(FacetFrame& frame, Ridge& ridge) {
  if (ridge.pending < 0) return true;
  const int i = ridge.pending;
  const Mask F = frame.faces[i]->mask, T = ridge.face.masks[i];
  std::array<LegFace*, kMaxSummands> faces = frame.faces;
  faces[i] = &Face(i, T);
  Columns6 M = Directions(faces, 1);
  M.col(M.cols() - 1) = tables_.normals[frame.f];
  Vec6 d = W_[i].col(std::countr_zero(F & ~T)) - W_[i].col(std::countr_zero(T));
  const double length = d.norm();
  if (!OrthogonaliseAgainst(M, d) || !(d.norm() > kRelativeRankTolerance * length)) {
    return Fail("a ridge of a product facet has no normal");
  }
  ridge.normal = -d.normalized();
  ridge.pending = -1;
  return true;
}

Columns6 FacetWalk::Directions(const std::array<LegFace*, kMaxSummands>& faces, int extra) const {
  int dims = 0;
  for (int i = 0; i < L_; ++i) dims += faces[i]->dim;
  Columns6 M(6, dims + extra);
  for (int i = 0, column = 0; i < L_; ++i) {
    const LegFace& face = *faces[i];
    for (int t = 1; t <= face.dim; ++t) M.col(column++) = W_[i].col(face.span[t]) - W_[i].col(face.span[0]);
  }
  return M;
}

Basis6 FacetWalk::FaceBasis(const FaceKey& S) {
  SpanCounter span(k_, kRelativeRankTolerance);
  AddDirections(S, span);
  Basis6 B(6, span.rank());
  for (int q = 0; q < span.rank(); ++q) B.col(q) = Vector(span, q, k_);
  return B;
}

void FacetWalk::FaceSummands(const FaceKey& S, unsigned legs, const Basis6& B) {
  facet_basis_ = B;
  std::vector<std::vector<int>>& members = tables_.sub_members;
  std::vector<PointSummand>& summands = tables_.sub_summands;
  members.resize(L_);
  summands.resize(L_);
  for (int i = 0; i < L_; ++i) {
    const bool kept = (legs >> i) & 1;
    const Mask face = kept ? S.masks[i] : S.masks[i] & (~S.masks[i] + 1);  // else its first point
    members[i].clear();
    summands[i].facets.clear();
    std::array<int, kMaxSummandVertices> position{};
    for (Mask m = face; m; m &= m - 1) {
      position[std::countr_zero(m)] = static_cast<int>(members[i].size());
      members[i].push_back(std::countr_zero(m));
    }
    summands[i].points.resize(B.cols(), static_cast<Eigen::Index>(members[i].size()));
    for (size_t c = 0; c < members[i].size(); ++c) {
      summands[i].points.col(static_cast<Eigen::Index>(c)) = B.transpose() * W_[i].col(members[i][c]);
    }
    if (!kept) continue;
    for (Mask T : FaceFacets(i, Face(i, face))) {
      Mask local = 0;
      for (Mask m = T; m; m &= m - 1) local |= Mask{1} << position[std::countr_zero(m)];
      summands[i].facets.push_back(local);
    }
  }
}

FacetWalk FacetWalk::SubWalk(const FaceKey& S, unsigned legs, const Basis6& B) {
  FaceSummands(S, legs, B);
  std::vector<std::vector<int>>& global = tables_.sub_global;
  global.resize(L_);
  for (int i = 0; i < L_; ++i) {
    global[i].clear();
    for (int local : tables_.sub_members[i]) global[i].push_back(global_[i][local]);
  }
  return FacetWalk(workspace_, tables_.sub_summands, memo_, &global, to_top_ * facet_basis_.topRows(k_), depth_ + 1);
}

FaceKey FacetWalk::ToGlobal(const FaceKey& S) const {
  FaceKey key;
  for (int i = 0; i < L_; ++i) {
    for (Mask m = S.masks[i]; m; m &= m - 1) key.masks[i] |= Mask{1} << global_[i][std::countr_zero(m)];
  }
  return key;
}

FaceKey FacetWalk::ToLocal(const FaceKey& global) const {
  FaceKey key;
  for (int i = 0; i < L_; ++i) {
    for (size_t local = 0; local < global_[i].size(); ++local) {
      key.masks[i] |= ((global.masks[i] >> global_[i][local]) & 1) << local;
    }
  }
  return key;
}

std::vector<VertexKey> FacetWalk::MemberKeys(const FaceKey& S) const {
  std::vector<VertexKey> keys(1, VertexKey{});
  for (int i = 0; i < L_; ++i) {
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

int FacetWalk::AddFacet(Vec6 u, const FaceKey& S) {
  std::array<LegFace*, kMaxSummands> faces{};  // deque elements: they stay put
  int dims = 0;
  for (int i = 0; i < L_; ++i) faces[i] = &Face(i, S.masks[i]), dims += faces[i]->dim;
  if (dims == k_ - 1) {
    // Usually: then the k − 1 spanning directions must be independent.
    if (!OrthogonaliseAgainst(Directions(faces), u)) return -1;
  } else {
    SpanCounter span(k_, kRelativeRankTolerance);
    AddDirections(S, span);
    if (span.rank() != k_ - 1) return -1;
    for (int q = 0; q < k_ - 1; ++q) {
      const Vec6 e = Vector(span, q, k_);
      u -= u.dot(e) * e;
    }
  }
  const double length = u.norm();
  if (!(length > 0.0)) return -1;
  u /= length;
  double value = 0.0;
  const FaceKey face = Support(u, &value);
  if (!(face == S)) {
    SpanCounter other(k_, kRelativeRankTolerance);
    AddDirections(face, other);
    if (other.rank() != k_ - 1) return -1;
  }
  return Record(face, u, value, face == S ? &faces : nullptr);
}

int FacetWalk::Record(const FaceKey& face, const Vec6& u, double value,
                      const std::array<LegFace*, kMaxSummands>* known_faces) {
  const auto [f, inserted] = tables_.faces.Insert(face);
  if (!inserted) return f;
  tables_.normals.push_back(u);
  tables_.values.push_back(value);
  tables_.degenerate_of.push_back(-1);
  tables_.first_ridge.push_back(static_cast<int>(tables_.ridge_of.size()));
  // Deque elements, which stay put; the reference into the table is used
  // before any facet is added.
  std::array<LegFace*, kMaxSummands>& faces = tables_.facet_faces.emplace_back();
  int dims = 0;
  for (int i = 0; i < L_; ++i) {
    faces[i] = known_faces ? (*known_faces)[i] : &Face(i, face.masks[i]);
    dims += faces[i]->dim;
  }
  if (dims == k_ - 1) {
    ForEachProductRidge(face, faces,
                        [&](const FaceKey& R, std::uint64_t sum, int) { tables_.ridge_of.push_back(Side(R, sum, f)); });
    return f;
  }
  if (tables_.degenerate_count == static_cast<int>(tables_.degenerate_ridges.size())) {
    tables_.degenerate_ridges.emplace_back();
  }
  tables_.degenerate_of[f] = tables_.degenerate_count++;
  std::vector<Ridge>& ridges = tables_.degenerate_ridges[tables_.degenerate_of[f]];
  ridges.clear();
  if (!DegenerateRidges(face, u, ridges)) {
    broken_ = true;
    return -1;
  }
  for (Ridge& ridge : ridges) {
    ridge.sum = FaceKeyHash::Sum(ridge.face);
    tables_.ridge_of.push_back(Side(ridge.face, ridge.sum, f));
  }
  return f;
}

}  // namespace actpoly::internal::minkowski
