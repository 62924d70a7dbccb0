#include "core/group/point_selection.hpp"
// Placeholder until the owner's implementation lands: nothing is picked.
namespace ink {
PointPick pickInLasso(const std::vector<Stroke>&, std::span<const Vec2>) { return {}; }
PointPick pickInBox(const std::vector<Stroke>&, Vec2, Vec2) { return {}; }
std::vector<double> placesAlong(const StrokePath& path) { return std::vector<double>(path.points.size(), 0.0); }
std::vector<GroupSpan> spansOf(const std::vector<Stroke>&, const PointPick&) { return {}; }
PointPick pickOf(const std::vector<Stroke>&, const std::vector<GroupSpan>&) { return {}; }
std::size_t pointCount(const PointPick& pick) {
  std::size_t n = 0;
  for (const PickedPoints& p : pick) n += p.indices.size();
  return n;
}
}  // namespace ink
