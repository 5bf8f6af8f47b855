#include "facet_walk.h"

#include <numeric>
#include <unordered_set>

#include "actpoly/geometry/demand.h"
#include "actpoly/geometry/tolerances.h"
#include "linear_hull.h"
#include "rotation.h"

namespace actpoly::internal::minkowski {

void WalkTables::Clear() {
  facets.Clear();
  normals.clear();
  values.clear();
  ridges.Clear();
  facet_faces.clear();
  degenerate_of.clear();
  degenerate_count = 0;
}

WalkTables& WalkWorkspace::At(int depth) {
  ACTPOLY_DEMAND(depth >= 0 && depth < static_cast<int>(depths_.size()));
  depths_[depth].Clear();
  return depths_[depth];
}

FacetWalk::FacetWalk(WalkWorkspace& workspace, const std::vector<PointSummand>& summands,
                     std::shared_ptr<FaceMemo> memo, const std::vector<std::vector<int>>* global, const Basis6& to_top,
                     int depth)
    : workspace_(workspace),
      tables_(workspace.At(depth)),
      depth_(depth),
      memo_(memo ? std::move(memo) : std::make_shared<FaceMemo>()) {
  const int count = static_cast<int>(summands.size());
  summands_.Resize(count);
  const Eigen::Index d = summands.front().points.rows();
  offset_ = Point6::Zero(d);
  std::array<Point6, kMaxSummands> centroids;
  Eigen::Index columns = 0;
  for (int i = 0; i < count; ++i) {
    centroids[i] = summands[i].points.rowwise().mean();
    offset_ += centroids[i];
    columns += summands[i].points.cols();
  }
  if (to_top.size() == 0) {
    Eigen::MatrixXd directions(d, columns);
    for (int i = 0, first = 0; i < count; first += static_cast<int>(summands[i].points.cols()), ++i) {
      directions.middleCols(first, summands[i].points.cols()) = summands[i].points.colwise() - centroids[i];
    }
    const SpanBasis hull = Span(directions, static_cast<int>(d));
    dimension_ = hull.rank;
    basis_ = hull.Q.leftCols(dimension_);
    complement_ = hull.Q.rightCols(d - dimension_);
    to_top_ = basis_;
  } else {
    // A sub-walk's summands are given in their facet's own coordinates,
    // which they span.
    dimension_ = static_cast<int>(d);
    basis_ = Basis6::Identity(d, d);
    complement_.resize(d, 0);
    to_top_ = to_top;
  }
  for (int i = 0; i < count; ++i) {
    summands_[i].Reset(basis_.transpose() * (summands[i].points.colwise() - centroids[i]), summands[i].facets,
                       dimension_, global ? &(*global)[i] : nullptr);
  }
}

Vec6 FacetWalk::StartDirection() const {
  // Fixed and irrational-looking, so that it is generic for real inputs.
  static const double kStart[6] = {0.8173, -0.3109, 0.5407, 0.2213, -0.6871, 0.1597};
  Vec6 u = Vec6::Zero();
  u.head(dimension_) = Eigen::Map<const Eigen::VectorXd>(kStart, dimension_).normalized();
  return u;
}

int FacetWalk::FacetAt(Vec6 u) {
  if (!LiftToFacet(summands_, dimension_, u)) {
    Fail("could not reach a first facet");
    return -1;
  }
  const int f = AddFacet(u, summands_.Support(u));
  if (f < 0 && !broken_) Fail("could not reach a first facet");
  return f;
}

bool FacetWalk::Walk() {
  if (dimension_ == 0) return true;
  Vec6 u = StartDirection();
  if (dimension_ == 1) {
    AddFacet(u, summands_.Support(u));
    AddFacet(-u, summands_.Support(-u));
    return true;
  }
  if (FacetAt(u) < 0) return false;
  // Facets are walked in the order they are found. A ridge is crossed
  // only while the facet on its other side is not found: a found facet's
  // ridges are in the ridge table from the moment it is found.
  std::vector<Ridge>& ridges = tables_.scratch_ridges;
  for (int f = 0; f < num_facets(); ++f) {
    FacetFrame frame(f);
    ridges.clear();
    if (!Ridges(frame, ridges, false, true)) return false;
    for (Ridge& ridge : ridges) {
      if (CrossByRotation(frame, ridge) < 0) return false;
    }
  }
  return true;
}

int FacetWalk::CrossByRotation(FacetFrame& frame, Ridge& ridge) {
  const int f = frame.f;
  if (!RidgeNormal(frame, ridge)) return -1;
  FaceKey reached;
  const Vec6 next = Rotate(summands_, tables_.normals[f], ridge.normal, ridge.face, &reached);
  if (next.isZero()) {
    Fail("a ridge has no neighbouring facet");
    return -1;
  }
  int g = tables_.facets.Find(reached);
  // A new facet is usually the face reached; AddFacet keys it by its own
  // support query, so a wrong guess cannot make a wrong facet.
  if (g < 0) g = AddFacet(next, reached);
  if (!broken_ && (g < 0 || g == f)) {
    const FaceKey neighbour = summands_.Support(next);
    g = tables_.facets.Find(neighbour);
    if (g < 0) g = AddFacet(next, neighbour);
  }
  if (broken_) return -1;
  if (g < 0) {
    Fail("a rotation did not land on a facet");
    return -1;
  }
  AttachBoth(ridge, f, g);
  return g;
}

bool FacetWalk::FacetVertexKeys(int f, std::vector<VertexKey>& keys) {
  const FaceKey& S = tables_.facets.key(f);
  if (summands_.FaceDimensionSum(S) == dimension_ - 1) {
    keys = summands_.MemberKeys(S);
    return true;
  }
  const std::vector<std::vector<int>>& members = tables_.sub_members;
  FacetWalk sub = SubWalk(S, FaceBasis(S));
  if (!sub.Walk()) return Fail(sub.message());
  std::vector<VertexKey> sub_keys;
  if (!sub.AllVertexKeys(sub_keys)) return Fail(sub.message());
  keys.clear();
  for (const VertexKey& sub_key : sub_keys) {
    VertexKey key{};
    for (int i = 0; i < summands_.size(); ++i) key[i] = static_cast<std::uint8_t>(members[i][sub_key[i]]);
    keys.push_back(key);
  }
  return true;
}

bool FacetWalk::AllVertexKeys(std::vector<VertexKey>& keys) {
  keys.clear();
  if (dimension_ == 0) {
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

bool FacetWalk::Ridges(FacetFrame& frame, std::vector<Ridge>& ridges, bool with_normals, bool open_only) {
  const int f = frame.f;
  const int* number = tables_.ridges.Listed(f);
  auto open = [&] { return !open_only || tables_.ridges.IsOpen(*number++); };
  if (tables_.degenerate_of[f] >= 0) {
    for (const Ridge& ridge : tables_.degenerate_ridges[tables_.degenerate_of[f]]) {
      if (open()) ridges.push_back(ridge);
    }
    return true;
  }
  SummandFacePointers& faces = frame.faces;
  faces = tables_.facet_faces[f];
  ForEachProductRidge(tables_.facets.key(f), faces, [&](const FaceKey& R, std::uint64_t sum, int i) {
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
  SummandFacePointers faces = frame.faces;
  faces[i] = &summands_[i].Face(T);
  Columns6 M = summands_.Directions(faces, 1);
  M.col(M.cols() - 1) = tables_.normals[frame.f];
  const Points6& W = summands_[i].points();
  Vec6 d = W.col(std::countr_zero(F & ~T)) - W.col(std::countr_zero(T));
  const double length = d.norm();
  if (!OrthogonaliseAgainst(M, d) || !(d.norm() > kRelativeRankTolerance * length)) {
    return Fail("a ridge of a product facet has no normal");
  }
  ridge.normal = -d.normalized();
  ridge.pending = -1;
  return true;
}

Basis6 FacetWalk::FaceBasis(const FaceKey& S) {
  SpanCounter span(dimension_, kRelativeRankTolerance);
  summands_.AddDirections(S, span);
  Basis6 B(6, span.rank());
  for (int q = 0; q < span.rank(); ++q) B.col(q) = BasisVector(span, q, dimension_);
  return B;
}

void FacetWalk::FaceSummands(const FaceKey& S, const Basis6& B) {
  std::vector<std::vector<int>>& members = tables_.sub_members;
  std::vector<PointSummand>& sub = tables_.sub_summands;
  const int count = summands_.size();
  members.resize(count);
  sub.resize(count);
  for (int i = 0; i < count; ++i) {
    const Points6& W = summands_[i].points();
    members[i].clear();
    sub[i].facets.clear();
    std::array<int, kMaxSummandVertices> position{};
    for (Mask m = S.masks[i]; m; m &= m - 1) {
      position[std::countr_zero(m)] = static_cast<int>(members[i].size());
      members[i].push_back(std::countr_zero(m));
    }
    sub[i].points.resize(B.cols(), static_cast<Eigen::Index>(members[i].size()));
    for (size_t c = 0; c < members[i].size(); ++c) {
      sub[i].points.col(static_cast<Eigen::Index>(c)) = B.transpose() * W.col(members[i][c]);
    }
    for (Mask T : summands_[i].FaceFacets(summands_[i].Face(S.masks[i]))) {
      Mask local = 0;
      for (Mask m = T; m; m &= m - 1) local |= Mask{1} << position[std::countr_zero(m)];
      sub[i].facets.push_back(local);
    }
  }
}

FacetWalk FacetWalk::SubWalk(const FaceKey& S, const Basis6& B) {
  FaceSummands(S, B);
  std::vector<std::vector<int>>& global = tables_.sub_global;
  global.resize(summands_.size());
  for (int i = 0; i < summands_.size(); ++i) {
    global[i].clear();
    for (int local : tables_.sub_members[i]) global[i].push_back(summands_[i].global()[local]);
  }
  return FacetWalk(workspace_, tables_.sub_summands, memo_, &global, to_top_ * B.topRows(dimension_), depth_ + 1);
}

bool FacetWalk::DegenerateRidges(const FaceKey& S, const Vec6& u, std::vector<Ridge>& ridges) {
  // Keyed without the summands whose face is one point: the face is then a
  // translate of every face with the same others, and so are its ridges,
  // which keep those points.
  FaceKey points, global = summands_.ToGlobal(S);
  for (int i = 0; i < summands_.size(); ++i) {
    if (std::has_single_bit(S.masks[i])) points.masks[i] = S.masks[i], global.masks[i] = 0;
  }
  if (const auto known = memo_->find(global); known != memo_->end()) {
    for (const KnownRidge& ridge : known->second) {
      Vec6 r = Vec6::Zero();
      r.head(dimension_) = to_top_.transpose() * ridge.normal.head(to_top_.rows());
      FaceKey face = summands_.ToLocal(ridge.face);
      for (int i = 0; i < summands_.size(); ++i) face.masks[i] |= points.masks[i];
      ridges.push_back({face, r.normalized()});
    }
    return true;
  }
  const size_t first = ridges.size();
  if (!tables_.enumerator.Enumerate(summands_, dimension_, S, u, ridges, &message_)) return false;
  std::vector<KnownRidge> known;
  for (size_t q = first; q < ridges.size(); ++q) {
    Vec6 top = Vec6::Zero();
    top.head(to_top_.rows()) = to_top_ * ridges[q].normal.head(dimension_);
    FaceKey face = summands_.ToGlobal(ridges[q].face);
    for (int i = 0; i < summands_.size(); ++i) face.masks[i] = points.masks[i] ? 0 : face.masks[i];
    known.push_back({face, top});
  }
  memo_->emplace(global, std::move(known));
  return true;
}

int FacetWalk::AddFacet(Vec6 u, const FaceKey& S) {
  const SummandFacePointers faces = summands_.Faces(S);  // deque elements: they stay put
  int dims = 0;
  for (int i = 0; i < summands_.size(); ++i) dims += faces[i]->dim;
  if (dims == dimension_ - 1) {
    // Usually: then the k − 1 spanning directions must be independent.
    if (!OrthogonaliseAgainst(summands_.Directions(faces), u)) return -1;
  } else {
    SpanCounter span(dimension_, kRelativeRankTolerance);
    summands_.AddDirections(S, span);
    if (span.rank() != dimension_ - 1) return -1;
    for (int q = 0; q < dimension_ - 1; ++q) {
      const Vec6 e = BasisVector(span, q, dimension_);
      u -= u.dot(e) * e;
    }
  }
  const double length = u.norm();
  if (!(length > 0.0)) return -1;
  u /= length;
  double value = 0.0;
  const FaceKey face = summands_.Support(u, &value);
  if (!(face == S)) {
    SpanCounter other(dimension_, kRelativeRankTolerance);
    summands_.AddDirections(face, other);
    if (other.rank() != dimension_ - 1) return -1;
  }
  return Record(face, u, value, face == S ? &faces : nullptr);
}

int FacetWalk::Record(const FaceKey& face, const Vec6& u, double value, const SummandFacePointers* known_faces) {
  const auto [f, inserted] = tables_.facets.Insert(face);
  if (!inserted) return f;
  tables_.normals.push_back(u);
  tables_.values.push_back(value);
  tables_.degenerate_of.push_back(-1);
  tables_.ridges.BeginFacet();
  SummandFacePointers& faces = tables_.facet_faces.emplace_back(known_faces ? *known_faces : summands_.Faces(face));
  int dims = 0;
  for (int i = 0; i < summands_.size(); ++i) dims += faces[i]->dim;
  if (dims == dimension_ - 1) {
    // `faces` is used before any facet is added (which may move it).
    ForEachProductRidge(face, faces, [&](const FaceKey& R, std::uint64_t sum, int) {
      tables_.ridges.List(tables_.ridges.Attach(R, sum, f));
    });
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
    tables_.ridges.List(tables_.ridges.Attach(ridge.face, ridge.sum, f));
  }
  return f;
}

}  // namespace actpoly::internal::minkowski
