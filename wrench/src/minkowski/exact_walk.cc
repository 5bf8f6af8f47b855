#include "exact_walk.h"

#include <algorithm>
#include <bit>
#include <cmath>

#include "actpoly/geometry/demand.h"

namespace actpoly::internal::minkowski {
namespace {

/** Whether face `big` contains face `small`, summand by summand. */
bool Contains(const FaceKey& big, const FaceKey& small) {
  Mask missing = 0;
  for (int i = 0; i < kMaxSummands; ++i) missing |= small.masks[i] & ~big.masks[i];
  return missing == 0;
}

}  // namespace

bool ExactWalk::Run() {
  ridges_.Clear();
  sides_.clear();
  registered_ = 0;
  degenerate_of_.clear();
  degenerate_count_ = 0;
  shapes_.Clear();
  shape_ridges_.clear();
  ACTPOLY_DEMAND(facets_.facets().empty());
  if (!facets_.Run(1)) return Fail(facets_.message());
  if (facets_.facets().empty()) return Fail("no first facet");
  if (!Register()) return false;
  for (size_t f = 0; f < facets_.facets().size(); ++f) {
    const EnumeratedFacet facet = facets_.facets()[f];  // a copy: facets() grows
    const bool walked = ForEachRidge(static_cast<int>(f), [&](EnumeratedFacet& ridge, int j) {
      if (sides_[ridges_.Find(ridge.face)] >= 2) return true;
      if (j >= 0) CompleteProductRidge(facet, ridge, j);
      return Cross(static_cast<int>(f), facet, ridge) && Register();
    });
    if (!walked) return false;
  }
  return true;
}

bool ExactWalk::Register() {
  for (; registered_ < facets_.facets().size(); ++registered_) {
    const int f = static_cast<int>(registered_);
    degenerate_of_.push_back(-1);
    if (!facets_.facets()[f].product) {
      // Facets whose faces differ only in summands that are single points
      // lie on parallel hyperplanes and have the same ridges but for those
      // points (the points take no part in deciding them).
      const FaceKey& S = facets_.facets()[f].face;
      FaceKey shape = S;
      for (Mask& m : shape.masks) m = std::has_single_bit(m) ? 0 : m;
      const auto [id, inserted] = shapes_.Insert(shape);
      degenerate_of_[f] = degenerate_count_;
      std::vector<EnumeratedFacet>& ridges = NextDegenerate();
      if (inserted) {
        shape_ridges_.push_back(degenerate_of_[f]);
        if (!facets_.Ridges(f, ridges)) return Fail(facets_.message());
      } else {
        ridges = degenerate_ridges_[shape_ridges_[id]];
        for (EnumeratedFacet& ridge : ridges) {
          for (int i = 0; i < kMaxSummands; ++i)
            ridge.face.masks[i] = shape.masks[i] ? ridge.face.masks[i] : S.masks[i];
        }
      }
    }
    ForEachRidge(f, [&](const EnumeratedFacet& ridge, int) {
      const auto [r, inserted] = ridges_.Insert(ridge.face);
      if (inserted) sides_.push_back(0);
      ++sides_[r];
      return true;
    });
  }
  return true;
}

std::vector<EnumeratedFacet>& ExactWalk::NextDegenerate() {
  if (degenerate_count_ == static_cast<int>(degenerate_ridges_.size())) degenerate_ridges_.emplace_back();
  std::vector<EnumeratedFacet>& ridges = degenerate_ridges_[degenerate_count_++];
  ridges.clear();
  return ridges;
}

template <typename Visit>
bool ExactWalk::ForEachRidge(int f, const Visit& visit) {
  if (degenerate_of_[f] >= 0) {
    for (EnumeratedFacet& ridge : degenerate_ridges_[degenerate_of_[f]]) {
      if (!visit(ridge, -1)) return false;
    }
    return true;
  }
  const FaceKey S = facets_.facets()[f].face;
  for (int j = 0; j < facets_.num_summands(); ++j) {
    const std::vector<FacetEnumeration::Option>& options = facets_.options(j);
    const int dim = options[facets_.OptionOf(j, S.masks[j])].dim;
    auto visit_face = [&](Mask T) {
      EnumeratedFacet ridge;
      ridge.face = S;
      ridge.face.masks[j] = T;
      return visit(ridge, j);
    };
    if (dim == 1) {
      for (Mask m = S.masks[j]; m; m &= m - 1) {
        if (!visit_face(m & -m)) return false;
      }
      continue;
    }
    if (dim == 0) continue;
    for (const FacetEnumeration::Option& option : options) {
      if (option.dim == dim - 1 && (option.points & ~S.masks[j]) == 0 && !visit_face(option.points)) return false;
    }
  }
  return true;
}

void ExactWalk::CompleteProductRidge(const EnumeratedFacet& facet, EnumeratedFacet& ridge, int j) const {
  for (int i = 0; i < facets_.num_summands(); ++i) ridge.choice[i] = facets_.OptionOf(i, ridge.face.masks[i]);
  Eigen::Matrix<double, 6, 5> Q;
  int columns = 0;
  auto add = [&](Vec6 w) {
    for (int pass = 0; pass < 2; ++pass) {
      for (int p = 0; p < columns; ++p) w -= Q.col(p).dot(w) * Q.col(p);
    }
    const double length = w.norm();
    if (length > 0.0 && columns < 5) Q.col(columns++) = w / length;
  };
  add(facet.normal);
  for (int i = 0; i < facets_.num_summands(); ++i) {
    const FacetEnumeration::Option& option = facets_.options(i)[ridge.choice[i]];
    for (int q = 0; q < option.dim; ++q) add(option.rows[q]);
  }
  const Mask T = ridge.face.masks[j];
  Vec6 r = facets_.Point(j, std::countr_zero(T)) - facets_.Point(j, std::countr_zero(facet.face.masks[j] & ~T));
  for (int pass = 0; pass < 2; ++pass) {
    for (int p = 0; p < columns; ++p) r -= Q.col(p).dot(r) * Q.col(p);
  }
  ridge.normal = r.normalized();
}

bool ExactWalk::Cross(int f, const EnumeratedFacet& facet, const EnumeratedFacet& ridge) {
  Candidates(facet, ridge);
  for (const Candidate& candidate : candidates_) {
    std::array<int, kMaxSummands> extended = ridge.choice;
    extended[candidate.summand] = candidate.option;
    if (!facets_.Decide(extended)) return Fail(facets_.message());
    for (int g : facets_.found()) {
      if (g != f && Contains(facets_.facets()[g].face, ridge.face)) return true;
    }
  }
  return Fail("a ridge of facet " + std::to_string(f) + " has no facet across it");
}

void ExactWalk::Candidates(const EnumeratedFacet& facet, const EnumeratedFacet& ridge) {
  candidates_.clear();
  for (int k = 0; k < facets_.num_summands(); ++k) {
    const std::vector<FacetEnumeration::Option>& options = facets_.options(k);
    const FacetEnumeration::Option& chosen = options[ridge.choice[k]];
    // A point: the ridge's vertex of summand k.
    const Mask T = chosen.dim == 0 ? ridge.face.masks[k] & -ridge.face.masks[k] : chosen.points;
    const Mask S = facet.face.masks[k];
    const Vec6 base = facets_.Point(k, std::countr_zero(T));
    for (int o : facets_.Covering(k, ridge.choice[k], T)) {
      const FacetEnumeration::Option& option = options[o];
      if ((option.points & ~S) == 0) continue;
      // The rotation n cos θ + r sin θ reaches the face's points off the
      // facet when a cos θ + b sin θ = 0, a = (x − base)·n < 0 and
      // b = (x − base)·r: cot θ = b / −a, the larger the sooner.
      const Vec6 d = facets_.Point(k, std::countr_zero(option.points & ~S)) - base;
      const double a = d.dot(facet.normal), b = d.dot(ridge.normal);
      candidates_.push_back({a < 0.0 ? b / a : b > 0.0 ? -INFINITY : INFINITY, k, o});
    }
  }
  std::sort(candidates_.begin(), candidates_.end(),
            [](const Candidate& a, const Candidate& b) { return a.order < b.order; });
}

}  // namespace actpoly::internal::minkowski
