#pragma once
// A wandering stroke of G1-joined cubics of 8-30 px (what the fitter makes of about 200
// samples), its width swelling between `wMin` and `wMax`: the synthetic documents of the
// render and brush benchmarks.
#include <cmath>
#include <random>

#include "core/stroke/stroke.hpp"

namespace ink::test {

inline Stroke wanderingStroke(std::mt19937& rng, Vec2 start, int segments, double wMin, double wMax,
                              float midAlpha = 1.0f) {
  std::uniform_real_distribution<double> turn(-0.9, 0.9), length(8, 30), width(wMin, wMax);
  Stroke s;
  double heading = std::uniform_real_distribution<double>(0, 6.283)(rng);
  Vec2 p = start, tangent{std::cos(heading), std::sin(heading)};
  float w = float(width(rng));
  for (int k = 0; k < segments; ++k) {
    double len = length(rng);
    heading += turn(rng);
    Vec2 dir{std::cos(heading), std::sin(heading)};
    Vec2 end = p + dir * len;
    float wEnd = float(width(rng));
    float ws[4] = {w, w + (wEnd - w) / 3, w + 2 * (wEnd - w) / 3, wEnd}, as[4] = {1, midAlpha, midAlpha, 1};
    s.path.append({{p, p + tangent * (len / 3), end - dir * (len / 3), end}}, ws, as);
    p = end, tangent = dir, w = wEnd;
  }
  return s;
}

}  // namespace ink::test
