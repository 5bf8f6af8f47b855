#include "exact_walk.h"

#include <algorithm>
#include <bit>
#include <cmath>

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
  crossed_.clear();
  if (!facets_.Run(1)) return Fail(facets_.message());
  if (facets_.facets().empty()) return Fail("no first facet");
  const int count = facets_.num_summands();
  for (size_t f = 0; f < facets_.facets().size(); ++f) {
    const EnumeratedFacet facet = facets_.facets()[f];  // a copy: facets() grows
    if (!facet.product) {
      if (!facets_.Ridges(static_cast<int>(f), ridges_)) return Fail(facets_.message());
      for (const EnumeratedFacet& ridge : ridges_) {
        if (crossed_.insert(ridge.face).second && !Cross(static_cast<int>(f), facet, ridge)) return false;
      }
      continue;
    }
    // A product facet's ridges: one S_j replaced by a facet T of it, the
    // ridge's normal the part of S_j's direction off T orthogonal to the
    // ridge's directions and the facet's normal.
    for (int j = 0; j < count; ++j) {
      const std::vector<FacetEnumeration::Option>& options = facets_.options(j);
      const int dim = options[facets_.OptionOf(j, facet.face.masks[j])].dim;
      if (dim == 0) continue;
      auto cross_to = [&](Mask T) {
        EnumeratedFacet ridge;
        ridge.face = facet.face;
        ridge.face.masks[j] = T;
        if (!crossed_.insert(ridge.face).second) return true;
        for (int i = 0; i < count; ++i) ridge.choice[i] = facets_.OptionOf(i, ridge.face.masks[i]);
        ridge.normal = RidgeNormal(facet, ridge, j);
        return Cross(static_cast<int>(f), facet, ridge);
      };
      if (dim == 1) {
        for (Mask m = facet.face.masks[j]; m; m &= m - 1) {
          if (!cross_to(m & -m)) return false;
        }
        continue;
      }
      for (const FacetEnumeration::Option& option : options) {
        if (option.dim == dim - 1 && (option.points & ~facet.face.masks[j]) == 0 && !cross_to(option.points)) {
          return false;
        }
      }
    }
  }
  return true;
}

Vec6 ExactWalk::RidgeNormal(const EnumeratedFacet& facet, const EnumeratedFacet& ridge, int j) const {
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
  return r.normalized();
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
    for (int o = 1; o < static_cast<int>(options.size()); ++o) {
      const FacetEnumeration::Option& option = options[o];
      if (option.dim != chosen.dim + 1 || (option.points & T) != T || (option.points & ~S) == 0) continue;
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
