#include "core/rig/bone.hpp"

namespace ink {

std::size_t Skeleton::boneIndex(std::string_view id) const {
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].id == id) return i;
  return kNoBone;
}

std::pair<double, double> weightsAt(const std::vector<WeightKnot>& knots, double at) {
  if (knots.empty()) return {1, 0};
  if (at <= knots.front().at) return {knots.front().first, knots.front().second};
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const WeightKnot& a = knots[k - 1];
    const WeightKnot& b = knots[k];
    if (at > b.at) continue;
    const double span = b.at - a.at;
    const double u = span > 0 ? (at - a.at) / span : 1;
    return {a.first + u * (b.first - a.first), a.second + u * (b.second - a.second)};
  }
  return {knots.back().first, knots.back().second};
}

}  // namespace ink
