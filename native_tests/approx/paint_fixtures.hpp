#pragma once
// Objects and poses for the paint tests: an ellipse drawn as a closed stroke (samples and its
// path as straight cubics, as the pen leaves them), an object of it, and poses turning it.
#include <cmath>
#include <string>
#include <vector>

#include "core/approx/approx_mesh.hpp"
#include "core/approx/approx_spec.hpp"
#include "core/approx/object_pose.hpp"
#include "core/approx/surface_ray.hpp"

namespace ink::paint_test {

/// An ellipse of semi-axes a (along x) and b around `centre`, as a closed stroke of `n` points.
inline Stroke ellipseStroke(Vec2 centre, double a, double b, int n = 96) {
  Stroke s;
  s.closed = true;
  std::vector<Vec2> q;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * M_PI * k / n;
    q.push_back(centre + Vec2{a * std::cos(t), b * std::sin(t)});
    Sample sample;
    sample.x = q.back().x, sample.y = q.back().y, sample.time = 8.0 * k;
    s.samples.push_back(sample);
  }
  const float w[4] = {2, 2, 2, 2}, al[4] = {1, 1, 1, 1};
  for (int k = 0; k < n; ++k) {
    const Vec2 p0 = q[std::size_t(k)], p3 = q[std::size_t((k + 1) % n)];
    s.path.append({{p0, p0 + (p3 - p0) / 3.0, p0 + 2.0 * (p3 - p0) / 3.0, p3}}, w, al);
  }
  return s;
}

inline ApproxObject ellipseObject(std::string id, Vec2 centre, double a, double b,
                                  ApproxShape shape = ApproxShape::Ellipsoid) {
  ApproxObject o;
  o.id = id;
  o.name = id;
  o.source = ellipseStroke(centre, a, b);
  o.shape = shape;
  return o;
}

inline Transform3 turnedBy(double yaw, double pitch = 0, double roll = 0, double scale = 1) {
  Transform3 t;
  t.rotate = {yaw, pitch, roll};
  t.scale = {scale, scale, scale};
  return t;
}

/// A pose of the whole model by `model`, its `objects` objects at rest.
inline ApproxPose poseOf(std::string extreme, Transform3 model, std::size_t objects = 1) {
  ApproxPose p;
  p.extremeId = std::move(extreme);
  p.model = model;
  p.objects.assign(objects, Transform3{});
  return p;
}

}  // namespace ink::paint_test
