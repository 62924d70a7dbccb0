#pragma once
// Small models for the in-betweening tests: strokes from a few joints, the house of the issue.
#include <cmath>
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace ink::test {

/// A stroke through the given joints, one cubic per pair (control points a third of the way,
/// bent sideways by `bend` px so the segments are curved), widths from w0 to w1 along it.
inline Stroke strokeThrough(std::string id, const std::vector<Vec2>& joints, double bend = 3.0,
                            float w0 = 2.0f, float w1 = 6.0f) {
  Stroke s;
  s.id = std::move(id);
  std::size_t n = joints.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    Vec2 a = joints[i], d = joints[i + 1], along = (d - a) / 3.0, side{-along.y, along.x};
    Vec2 b = a + along + bend * glm::normalize(side + Vec2{1e-12, 0}), c = d - along;
    float f0 = w0 + (w1 - w0) * float(i) / float(n), f1 = w0 + (w1 - w0) * float(i + 1) / float(n);
    const float w[4] = {f0, f0 + (f1 - f0) * 0.5f, f1 - (f1 - f0) * 0.25f, f1};
    const float al[4] = {1.0f, 0.9f, 0.8f, 1.0f};
    s.path.append({{a, b, c, d}}, w, al);
  }
  return s;
}

inline Extreme extremeAt(std::string id, std::vector<double> coords, std::vector<Stroke> curves) {
  return Extreme{std::move(id), std::move(coords), std::move(curves)};
}

/// The house of the issue: walls (closed, filled), roof and door, drawn as seen from yaw Y and
/// pitch X: turning narrows it, looking from above squashes it and shows more roof.
inline std::vector<Stroke> houseCurves(double yaw, double pitch) {
  double sx = std::cos(yaw * M_PI / 180.0), sy = std::cos(pitch * M_PI / 180.0);
  auto at = [&](double x, double y) { return Vec2{100 + x * sx + 0.3 * y * (1 - sx), 200 + y * sy}; };
  Stroke walls = strokeThrough("walls", {at(0, 0), at(80, 0), at(80, 60), at(0, 60), at(0, 0)}, 1.0);
  walls.closed = true;
  walls.style.fill = Rgba{0.9f, float(0.5 + yaw / 100), 0.4f, 1.0f};
  Stroke roof = strokeThrough("roof", {at(-10, 0), at(40, -40 - pitch / 3), at(90, 0)}, 2.0, 3.0f, 5.0f);
  roof.style.color = Rgba{float(yaw / 60), 0.1f, float(pitch / 90), 1.0f};
  Stroke door = strokeThrough("door", {at(30, 60), at(30, 30), at(50, 30), at(50, 60)}, 0.5);
  return {walls, roof, door};
}

inline Model house() {
  Model m = makeModel("house", "House");
  const double corners[4][2] = {{0, 0}, {0, 45}, {30, 0}, {30, 45}};
  for (int i = 0; i < 4; ++i)
    m.extremes.push_back(extremeAt("e" + std::to_string(i), {corners[i][0], corners[i][1]},
                                   houseCurves(corners[i][0], corners[i][1])));
  return m;
}

/// A model with only the yaw channel varying: one extreme per yaw value, curves from make(yaw).
template <class Make>
Model yawModel(const std::vector<double>& yaws, Make make) {
  Model m = makeModel("m", "M");
  for (std::size_t i = 0; i < yaws.size(); ++i)
    m.extremes.push_back(extremeAt("e" + std::to_string(i), {yaws[i], 0}, make(yaws[i])));
  return m;
}

inline const Stroke* find(const std::vector<Stroke>& drawing, const std::string& id) {
  for (const Stroke& s : drawing)
    if (s.id == id) return &s;
  return nullptr;
}

}  // namespace ink::test
