#include "core/export/stroke_outline.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/render/outline_walk.hpp"

namespace ink {

namespace {

Vec2 perp(Vec2 d) { return {-d.y, d.x}; }

// Chords of an arc of `radius` turning by `sweep`, counted as stroke_mesh.cpp counts them (its
// rim sits half a device px further out; the sagitta within the tolerance; even, so a cap's
// tip lies on the axis), so the outline has the mesh's very points.
int arcSteps(double radius, double sweep, int minSteps, const TessellationScale& scale) {
  const double x = scale.toleranceScene() / (radius + 0.5 / scale.devicePxPerScenePx);
  const double step = x >= 1 ? std::numbers::pi / 2 : 2.0 * (x < 0.1 ? std::sqrt(2.0 * x) : std::acos(1.0 - x));
  const int steps = std::clamp(int(std::ceil(sweep / step)), minSteps, 96);
  return steps + (steps & 1);
}

// Appends the points strictly inside an arc about `centre` of `radius`, from direction `u0`
// turning by `sweep` (the rims at either end are pushed by the caller).
void arcInterior(Ring& out, Vec2 centre, double radius, Vec2 u0, double sweep, const TessellationScale& scale,
                 int minSteps = 2) {
  const int steps = arcSteps(radius, std::abs(sweep), minSteps, scale);
  const double c = std::cos(sweep / steps), s = std::sin(sweep / steps);
  Vec2 u = u0;
  for (int k = 1; k < steps; ++k) {
    u = {c * u.x - s * u.y, s * u.x + c * u.y};
    out.push_back(centre + u * radius);
  }
}

}  // namespace

std::vector<Ring> strokeOutline(const StrokePath& path, bool closed, const TessellationScale& scale) {
  if (!(scale.devicePxPerScenePx > 0) || !std::isfinite(scale.devicePxPerScenePx)) return {};
  const double tol = scale.toleranceScene();
  std::vector<FlatPoint> pts;
  flattenPath(path, tol, pts);
  if (pts.empty()) return {};
  if (pts.size() == 1) {
    const FlatPoint& p = pts[0];
    Ring dot{p.at + Vec2{p.halfWidth, 0}};
    arcInterior(dot, p.at, p.halfWidth, {1, 0}, 2.0 * std::numbers::pi, scale, 8);
    return {dot};
  }
  // From here on the same walk as appendStrokeOutline, collecting each rim instead of quads.
  const OutlineWalk walk = planOutlineWalk(pts, closed, tol);
  const bool loop = walk.loop, loopCorner = walk.loopCorner;
  const std::size_t m = walk.m, start = walk.start, count = walk.count;
  auto dir = [&](std::size_t i) { return chordDirection(pts, m, i); };
  const double cosCorner = std::cos(kCornerTurnDeg * std::numbers::pi / 180.0);
  Ring left, right, startCap, endCap;  // rims in walking order; both caps from the left rim round to the right
  auto rims = [&](const FlatPoint& p, Vec2 n, double miter) {
    left.push_back(p.at + n * (miter * p.halfWidth));
    right.push_back(p.at - n * (miter * p.halfWidth));
  };
  Vec2 din = dir((start + m - 1) % m);
  for (std::size_t j = 0; j < count; ++j) {
    const std::size_t i = (start + j) % m;
    const FlatPoint& p = pts[i];
    const double h = p.halfWidth;
    if (!loop && j == m - 1) {
      const Vec2 n = perp(din);
      rims(p, n, 1.0);
      arcInterior(endCap, p.at, h, n, -std::numbers::pi, scale);  // through the way forward
      continue;
    }
    const Vec2 dout = dir(i);
    if (!loop && j == 0) {
      const Vec2 n = perp(dout);
      rims(p, n, 1.0);
      arcInterior(startCap, p.at, h, n, std::numbers::pi, scale);  // through the way back
      din = dout;
      continue;
    }
    if (loop && loopCorner && j == 0) {
      rims(p, perp(dout), 1.0);
      din = dout;
      continue;
    }
    if (glm::dot(din, dout) < cosCorner) {
      // A corner: the join's fan on the outer side, the corner point itself on the inner.
      const double turn = std::atan2(cross(din, dout), glm::dot(din, dout));
      const bool last = loop && j == count - 1;  // its way out is the first section
      Ring& outer = turn > 0 ? right : left;
      Ring& inner = turn > 0 ? left : right;
      const double side = turn > 0 ? -1.0 : 1.0;
      outer.push_back(p.at + side * perp(din) * h);
      arcInterior(outer, p.at, h, side * perp(din), turn, scale);
      inner.push_back(p.at - side * perp(din) * h);
      inner.push_back(p.at);
      if (!last) {
        outer.push_back(p.at + side * perp(dout) * h);
        inner.push_back(p.at - side * perp(dout) * h);
      }
      din = dout;
      continue;
    }
    // Smooth: one section on the bisector, mitred so both chords keep their width.
    Vec2 nb = perp(din) + perp(dout);
    const double len = glm::length(nb);
    nb = len > 1e-12 ? nb / len : perp(dout);
    rims(p, nb, 1.0 / std::max(glm::dot(nb, perp(dout)), 0.5));
    din = dout;
  }
  if (loop) {
    std::reverse(right.begin(), right.end());
    return {left, right};
  }
  // Left rim out, round the end, right rim back, round the start.
  Ring ring = left;
  ring.insert(ring.end(), endCap.begin(), endCap.end());
  ring.insert(ring.end(), right.rbegin(), right.rend());
  ring.insert(ring.end(), startCap.rbegin(), startCap.rend());
  return {ring};
}

float meanAlpha(const StrokePath& path, const TessellationScale& scale) {
  std::vector<FlatPoint> pts;
  flattenPath(path, scale.toleranceScene(), pts);
  if (pts.empty()) return 1.0f;
  if (pts.size() == 1) return pts[0].alpha;
  double sum = 0, length = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double l = glm::length(pts[i].at - pts[i - 1].at);
    sum += l * 0.5 * (double(pts[i].alpha) + double(pts[i - 1].alpha));
    length += l;
  }
  return length > 0 ? float(sum / length) : pts[0].alpha;
}

}  // namespace ink
