#include "core/editor/path_cut.hpp"

#include <algorithm>
#include <cmath>

#include "core/editor/stroke_geometry.hpp"

namespace ink {

namespace {

// The part [t0, t1] of c.
Cubic part(const Cubic& c, double t0, double t1) {
  Cubic out = c;
  if (t0 > 0) {
    if (t0 >= 1) return Cubic{{c.p[3], c.p[3], c.p[3], c.p[3]}};
    out = out.split(t0).second;
    t1 = (t1 - t0) / (1 - t0);
  }
  if (t1 < 1) out = out.split(std::max(t1, 0.0)).first;
  return out;
}

void appendPart(StrokePath& out, const StrokePath& path, std::size_t i, double t0, double t1) {
  Cubic c = part(path.segment(i), t0, t1);
  // Width and opacity are cubic Bernstein polynomials too: split them as one 2D curve.
  Cubic wa{{Vec2(path.widths[3 * i], path.alphas[3 * i]),
            Vec2(path.widths[3 * i + 1], path.alphas[3 * i + 1]),
            Vec2(path.widths[3 * i + 2], path.alphas[3 * i + 2]),
            Vec2(path.widths[3 * i + 3], path.alphas[3 * i + 3])}};
  wa = part(wa, t0, t1);
  float w[4], a[4];
  for (int k = 0; k < 4; ++k) w[k] = float(wa.p[k].x), a[k] = float(wa.p[k].y);
  if (!out.empty()) c.p[0] = out.points.back();  // exact continuity at a shared end
  out.append(c, w, a);
}

}  // namespace

StrokePath subPath(const StrokePath& path, double u0, double u1) {
  StrokePath out;
  std::size_t n = path.segmentCount();
  if (n == 0) return path;
  u0 = std::clamp(u0, 0.0, double(n));
  u1 = std::clamp(u1, u0, double(n));
  std::size_t i0 = std::min(std::size_t(u0), n - 1), i1 = std::min(std::size_t(u1), n - 1);
  for (std::size_t i = i0; i <= i1; ++i) {
    double t0 = i == i0 ? u0 - double(i0) : 0.0;
    double t1 = i == i1 ? u1 - double(i1) : 1.0;
    if (t1 - t0 <= 1e-12 && !(i == i0 && i == i1)) continue;
    appendPart(out, path, i, t0, t1);
  }
  return out;
}

std::vector<double> samplePositions(const StrokePath& path, const std::vector<Sample>& samples) {
  std::vector<double> out;
  out.reserve(samples.size());
  std::size_t n = path.segmentCount();
  if (n == 0) {
    out.assign(samples.size(), 0.0);
    return out;
  }
  std::size_t cursor = 0;
  double last = 0;
  for (const Sample& s : samples) {
    Vec2 q{s.x, s.y};
    double bestU = last, bestD = INFINITY;
    for (std::size_t i = cursor; i < std::min(n, cursor + 4); ++i) {
      Cubic c = path.segment(i);
      double t = c.nearestT(q), d = glm::distance(c.at(t), q);
      if (d < bestD) bestD = d, bestU = double(i) + t;
    }
    // A sample far from the window (a gap in the fit): fall back to the whole path.
    if (bestD > 4.0 * (maxWidth(path) + 1.0)) {
      PathHit h = nearestOnPath(path, q);
      if (h.distance < bestD) bestU = h.u;
    }
    last = std::max(last, bestU);
    cursor = std::min(std::size_t(last), n - 1);
    out.push_back(last);
  }
  return out;
}

}  // namespace ink
