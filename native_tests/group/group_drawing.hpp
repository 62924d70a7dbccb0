#pragma once
// Small drawings for the group tests: straight curves whose control points sit where a reader
// can place them by hand.
#include <string>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink::test {

/// A curve through `anchors` (scene px), each segment straight with its handles at 1/3 and 2/3.
inline Stroke straightCurve(std::string id, const std::vector<Vec2>& anchors) {
  Stroke s;
  s.id = std::move(id);
  const float w[4] = {2, 2, 2, 2}, a[4] = {1, 1, 1, 1};
  if (anchors.size() == 1) {
    s.path.points = {anchors[0]};
    s.path.widths = {2};
    s.path.alphas = {1};
  }
  for (std::size_t i = 0; i + 1 < anchors.size(); ++i) {
    Vec2 p = anchors[i], q = anchors[i + 1];
    s.path.append({{p, p + (q - p) / 3.0, p + 2.0 * (q - p) / 3.0, q}}, w, a);
  }
  return s;
}

}  // namespace ink::test
