#include "core/render/outline_walk.hpp"

#include <cmath>
#include <numbers>

#include "core/render/stroke_mesh.hpp"

namespace ink {

Vec2 chordDirection(const std::vector<FlatPoint>& pts, std::size_t m, std::size_t i) {
  Vec2 d = pts[(i + 1) % m].at - pts[i].at;
  double len = glm::length(d);
  return len > 0 ? d / len : Vec2{1, 0};
}

OutlineWalk planOutlineWalk(std::vector<FlatPoint>& pts, bool closed, double toleranceScene) {
  OutlineWalk w;
  w.loop = closed && pts.size() >= 4 && glm::length(pts.front().at - pts.back().at) <= 2.0 * toleranceScene;
  if (w.loop) pts.pop_back();
  w.m = pts.size();
  w.count = w.loop ? w.m + 1 : w.m;
  if (!w.loop) return w;
  const double cosCorner = std::cos(kCornerTurnDeg * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < w.m; ++i)
    if (glm::dot(chordDirection(pts, w.m, (i + w.m - 1) % w.m), chordDirection(pts, w.m, i)) < cosCorner) {
      w.start = i;
      w.loopCorner = true;
      return w;
    }
  w.count = w.m;
  return w;
}

}  // namespace ink
