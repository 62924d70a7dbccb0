#pragma once
// Recorded input for the Group and Deform tools: lassos and boxes drawn with the mouse, and
// checks on which control points moved.
#include <vector>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink::test {

/// A closed lasso through `corners` (CSS px = scene px at the default view), sampled densely.
inline void lasso(Editor& ed, const std::vector<Vec2>& corners) {
  std::vector<Sample> path;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    std::vector<Sample> edge = line(corners[i], corners[(i + 1) % corners.size()], 4.0);
    path.insert(path.end(), edge.begin(), edge.end() - 1);
  }
  path.push_back(path.front());
  for (std::size_t i = 0; i < path.size(); ++i) path[i].time = 4.0 * double(i);
  send(ed, strokeRecords(path, Device::Mouse));
}

/// A rectangular lasso from a to b.
inline void lassoBox(Editor& ed, Vec2 a, Vec2 b) { lasso(ed, {a, {b.x, a.y}, b, {a.x, b.y}}); }

inline bool inside(Vec2 p, Vec2 a, Vec2 b) {
  return p.x >= std::min(a.x, b.x) && p.x <= std::max(a.x, b.x) && p.y >= std::min(a.y, b.y) &&
         p.y <= std::max(a.y, b.y);
}

/// Picked indices of curve `id` in the editor's pick (empty if none).
inline std::vector<std::uint32_t> pickedOf(const Editor& ed, const std::string& id) {
  for (const PickedPoints& p : ed.pointPick())
    if (p.curveId == id) return p.indices;
  return {};
}

inline bool isPicked(const std::vector<std::uint32_t>& picked, std::size_t i) {
  for (std::uint32_t k : picked)
    if (k == i) return true;
  return false;
}

}  // namespace ink::test
