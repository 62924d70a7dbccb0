// Two bones sharing a part's points (a smooth elbow): each control point blends the two bones'
// transforms by the binding's weights at its place along the first bone.
#include <algorithm>

#include "core/anim/rigged_parts.hpp"

namespace ink {

namespace {

// The weights at place t: linear between knots, as at the nearest knot beyond the ends.
std::pair<double, double> weightsAt(const std::vector<WeightKnot>& knots, double t) {
  if (knots.empty()) return {1, 0};
  if (t <= knots.front().at) return {knots.front().first, knots.front().second};
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const WeightKnot& a = knots[k - 1];
    const WeightKnot& b = knots[k];
    if (t > b.at) continue;
    const double span = b.at - a.at;
    const double u = span > 0 ? (t - a.at) / span : 1;
    return {a.first + u * (b.first - a.first), a.second + u * (b.second - a.second)};
  }
  return {knots.back().first, knots.back().second};
}

}  // namespace

void placeWeighted(std::span<Stroke> strokes, const RiggedParts& parts, const RiggedView& view,
                   const DrawingTransform& second) {
  const DrawingTransform& first = view.place;
  // The rest bone as this drawing shows it; seen end on, as the front drawing shows it.
  const BoneView& b = parts.bones[view.bone];
  const BoneFrame& rest = parts.rest[view.bone];
  glm::dvec3 h = b.toDrawing * rest.head, t = b.toDrawing * rest.tail;
  Vec2 head{h.x, h.y}, along = Vec2{t.x, t.y} - head;
  if (lengthSquared(along) < 1e-12) head = {rest.head.x, rest.head.y}, along = Vec2{rest.tail.x, rest.tail.y} - head;
  const double len2 = lengthSquared(along);
  for (Stroke& s : strokes) {
    std::vector<Vec2>& points = s.path.points;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Vec2 q = points[k];
      const double place = len2 > 0 ? glm::dot(q - head, along) / len2 : 0;
      const auto [w1, w2] = weightsAt(view.weights, place);
      points[k] = first(q) * w1 + second(q) * w2;
      if (k < s.path.widths.size()) s.path.widths[k] *= float(w1 * first.widthScale + w2 * second.widthScale);
    }
  }
}

}  // namespace ink
