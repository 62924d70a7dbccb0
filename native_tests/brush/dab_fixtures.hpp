#pragma once
// Brush strokes built by hand for the dab tests: straight lines and curves of known length.
#include <vector>

#include "core/brush/dab.hpp"
#include "core/stroke/stroke.hpp"

namespace ink::test {

/// A straight stroke from a to b as one cubic (control points at thirds: uniform speed) with
/// constant width and opacity.
inline Stroke straightBrushStroke(Vec2 a, Vec2 b, float width, BrushKind kind = BrushKind::Paint,
                                  float alpha = 1.0f) {
  Stroke s;
  s.id = "s1";
  s.style.brush.kind = kind;
  s.style.brush.seed = 7;
  float w[4] = {width, width, width, width}, al[4] = {alpha, alpha, alpha, alpha};
  s.path.append(Cubic{{a, glm::mix(a, b, 1.0 / 3), glm::mix(a, b, 2.0 / 3), b}}, w, al);
  return s;
}

inline std::vector<Dab> dabsOf(const Stroke& s) {
  std::vector<Dab> out;
  appendDabs(s, out);
  return out;
}

}  // namespace ink::test
