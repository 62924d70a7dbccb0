// Two bones sharing a part's points (a smooth elbow): each control point blends the two bones'
// transforms by the binding's weights at its place along the first bone.
#include <algorithm>

#include "core/rig/rigged_parts.hpp"

namespace ink {

void placeWeighted(std::span<Stroke> strokes, const RiggedParts& parts, const RiggedView& view,
                   const DrawingTransform& second) {
  const DrawingTransform& first = view.place;
  // The rest bone as this drawing shows it (from its head where the drawing has it); seen end
  // on, as the front drawing shows it.
  const BoneView& b = parts.bones[view.bone];
  const BoneFrame& rest = parts.rest[view.bone];
  const glm::dvec3 a = b.toDrawing * (rest.tail - rest.head);
  const Vec2 head = view.drawnHead;
  Vec2 along{a.x, a.y};
  if (lengthSquared(along) < 1e-12) along = Vec2{rest.tail.x - rest.head.x, rest.tail.y - rest.head.y};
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
