// The vertices of the facets the enumeration or the exact walk found: a
// product facet's member sums, and a degenerate facet's members whose facet
// normals span R⁶.

#include <Eigen/SVD>
#include <algorithm>
#include <bit>
#include <unordered_map>

#include "actpoly/geometry/demand.h"
#include "facet_enumeration.h"

namespace actpoly::internal::minkowski {

template <typename Visit>
void FacetEnumeration::ForEachMember(const FaceKey& face, const Visit& visit) const {
  const int count = static_cast<int>(parts_.size());
  std::array<Mask, kMaxSummands> on{};
  for (int i = 0; i < count; ++i) on[i] = face.masks[i];
  std::array<Mask, kMaxSummands> left = on;
  VertexKey key{};
  for (int i = 0; i < count; ++i) key[i] = static_cast<std::uint8_t>(std::countr_zero(on[i]));
  // An odometer over the faces' vertices.
  while (true) {
    visit(key);
    int i = 0;
    for (; i < count; ++i) {
      left[i] &= left[i] - 1;
      if (left[i]) break;
      left[i] = on[i];
      key[i] = static_cast<std::uint8_t>(std::countr_zero(on[i]));
    }
    if (i == count) return;
    key[i] = static_cast<std::uint8_t>(std::countr_zero(left[i]));
  }
}

const Integer6& FacetEnumeration::ExactNormal(int f) {
  const EnumeratedFacet& facet = facets_[f];
  std::array<const Integer6*, 5> rows;
  int r = 0;
  for (size_t i = 0; i < parts_.size(); ++i) {
    const Option& option = parts_[i].options[facet.choice[i]];
    for (int q = 0; q < option.dim; ++q) rows[r++] = &option.exact_rows[q];
  }
  ACTPOLY_DEMAND(r == 5);
  if (const Integer6* known = known_.Find(facet.normal, kKeptNormalError, rows)) return *known;
  Integer6 n;
  ACTPOLY_DEMAND(IntegerNullVector({*rows[0], *rows[1], *rows[2], *rows[3], *rows[4]}, &n) == 5);
  return known_.Insert(std::move(n));
}

bool FacetEnumeration::NormalsSpan(const VertexKey& key) {
  std::vector<int> through;
  for (int f = 0; f < static_cast<int>(facets_.size()); ++f) {
    bool on = true;
    for (size_t i = 0; i < parts_.size() && on; ++i) on = (facets_[f].face.masks[i] >> key[i]) & 1;
    if (on) through.push_back(f);
  }
  if (through.size() < 6) return false;
  Eigen::MatrixXd N(6, static_cast<Eigen::Index>(through.size()));
  for (size_t c = 0; c < through.size(); ++c) N.col(static_cast<Eigen::Index>(c)) = facets_[through[c]].normal;
  // Far beyond the kept normals' errors: rank six. Else exactly, from the
  // normals of the choices that proved the facets.
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(N).singularValues();
  if (sigma[5] > 1e-7 * sigma[0]) return true;
  std::vector<Integer6> independent;
  for (int f : through) {
    independent.push_back(ExactNormal(f));
    if (IntegerRank(independent) < static_cast<int>(independent.size())) independent.pop_back();
    if (independent.size() == 6) return true;
  }
  return false;
}

void FacetEnumeration::Vertices(std::vector<VertexKey>& keys, std::vector<std::vector<int>>& on_facet) {
  keys.clear();
  on_facet.assign(facets_.size(), {});
  std::unordered_map<VertexKey, int, VertexKeyHash> index;
  auto add = [&](const VertexKey& key) {
    const auto [it, inserted] = index.try_emplace(key, static_cast<int>(keys.size()));
    if (inserted) keys.push_back(key);
    return it->second;
  };
  // A product facet's member sums are its vertices, hence the sum's.
  for (size_t f = 0; f < facets_.size(); ++f) {
    if (!facets_[f].product) continue;
    ForEachMember(facets_[f].face, [&](const VertexKey& key) { on_facet[f].push_back(add(key)); });
  }
  // A degenerate facet's member is a vertex when the normals of the facets
  // through it span R⁶.
  std::unordered_map<VertexKey, bool, VertexKeyHash> decided;
  for (size_t f = 0; f < facets_.size(); ++f) {
    if (facets_[f].product) continue;
    ForEachMember(facets_[f].face, [&](const VertexKey& key) {
      if (const auto known = index.find(key); known != index.end()) {
        on_facet[f].push_back(known->second);
        return;
      }
      auto [it, inserted] = decided.try_emplace(key, false);
      if (inserted) it->second = NormalsSpan(key);
      if (it->second) on_facet[f].push_back(add(key));
    });
  }
  for (std::vector<int>& on : on_facet) std::sort(on.begin(), on.end());
}

Eigen::MatrixXd FacetEnumeration::Points(const std::vector<VertexKey>& keys) const {
  Eigen::MatrixXd V = Eigen::MatrixXd::Zero(6, static_cast<Eigen::Index>(keys.size()));
  for (size_t c = 0; c < keys.size(); ++c) {
    for (size_t i = 0; i < parts_.size(); ++i) {
      V.col(static_cast<Eigen::Index>(c)) += parts_[i].G * parts_[i].faces.points.col(keys[c][i]);
    }
  }
  return V;
}

}  // namespace actpoly::internal::minkowski
