#include "core/render/flatten.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

constexpr int kMaxStepsPerSegment = 256;

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

float cleanWidth(float w) { return std::isfinite(w) ? std::clamp(w, 0.0f, 1e6f) : 0.0f; }
float cleanAlpha(float a) { return std::isfinite(a) ? std::clamp(a, 0.0f, 1.0f) : 1.0f; }

// asin(x) for 0 <= x <= 1: its Taylor series below 0.5 (within 0.1%; the first-order 1% of
// earlier versions was not worth the difference), the library call above.
double asinBound(double x) {
  if (x >= 0.5) return std::asin(std::min(x, 1.0));
  double x2 = x * x;
  return x * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0))));
}

// Total turning of the control polygon (radians): bounds the turning of the curve itself.
// The angle between unit legs u, v is 2 asin(|u - v| / 2).
double controlTurn(const Cubic& c) {
  double turn = 0;
  Vec2 prev{0, 0};
  bool havePrev = false;
  for (int k = 0; k < 3; ++k) {
    Vec2 leg = c.p[k + 1] - c.p[k];
    double len2 = lengthSquared(leg);
    if (len2 < 1e-18) continue;
    leg /= std::sqrt(len2);
    if (havePrev) {
      double d = glm::length(leg - prev);
      turn += 2.0 * asinBound(d * 0.5);
    }
    prev = leg;
    havePrev = true;
  }
  return turn;
}

// acos(1 - x) for x >= 0, from below (so steps derived from it err on the fine side): with
// t = sqrt(x / 2), acos(1 - x) = 2 asin(t), and the truncated series of asin lies below it.
double acosOneMinus(double x) { return x < 0.5 ? 2.0 * asinBound(std::sqrt(0.5 * x)) : std::acos(std::max(1.0 - x, -1.0)); }

// The cubic in power form, for cheap evaluation at many t.
struct PowerCubic {
  Vec2 a, b, c, d;
  explicit PowerCubic(const Cubic& q)
      : a(q.p[3] - q.p[0] + 3.0 * (q.p[1] - q.p[2])),
        b(3.0 * (q.p[0] - 2.0 * q.p[1] + q.p[2])),
        c(3.0 * (q.p[1] - q.p[0])),
        d(q.p[0]) {}
  Vec2 at(double t) const { return ((a * t + b) * t + c) * t + d; }
};

}  // namespace

int flattenSteps(const Cubic& c, const float widths[4], double toleranceScene) {
  double tol = std::max(toleranceScene, 1e-9);
  // Wang's formula for degree 3: n = sqrt(d(d-1)/8 * M / tol) with M the largest second
  // difference of the control points.
  double m = std::max(glm::length(c.p[0] - 2.0 * c.p[1] + c.p[2]), glm::length(c.p[1] - 2.0 * c.p[2] + c.p[3]));
  double steps = std::sqrt(0.75 * m / tol);
  // The half-width is a scalar cubic in t: the same bound keeps it linear within tolerance.
  double h[4];
  for (int k = 0; k < 4; ++k) h[k] = 0.5 * cleanWidth(widths[k]);
  double mw = std::max(std::abs(h[0] - 2 * h[1] + h[2]), std::abs(h[1] - 2 * h[2] + h[3]));
  steps = std::max(steps, std::sqrt(0.75 * mw / tol));
  // The outline at half-width hMax deviates by hMax * (1 - cos(step / 2)) per chord of
  // turning `step`: keep that within tolerance too.
  double hMax = std::max({h[0], h[1], h[2], h[3]});
  if (hMax > tol) {
    double maxTurnPerStep = 2.0 * acosOneMinus(tol / hMax);
    steps = std::max(steps, controlTurn(c) / maxTurnPerStep);
  }
  if (!std::isfinite(steps)) return kMaxStepsPerSegment;
  return std::clamp(int(std::ceil(steps)), 1, kMaxStepsPerSegment);
}

void flattenPath(const StrokePath& path, double toleranceScene, std::vector<FlatPoint>& out) {
  out.clear();
  auto push = [&](Vec2 at, float w, float a, std::uint32_t seg, float t) {
    if (!finite(at)) return;
    if (!out.empty()) {
      Vec2 d = at - out.back().at;
      double scale = 1.0 + std::max(std::abs(at.x), std::abs(at.y));
      if (lengthSquared(d) <= 1e-20 * scale * scale) {
        // Coincident: keep the wider of the two so a pause in the stroke keeps its blob.
        out.back().halfWidth = std::max(out.back().halfWidth, 0.5f * cleanWidth(w));
        return;
      }
    }
    out.push_back({at, 0.5f * cleanWidth(w), cleanAlpha(a), seg, t});
  };
  std::size_t n = path.segmentCount();
  if (path.points.empty()) return;
  if (path.widths.size() != path.points.size() || path.alphas.size() != path.points.size()) return;
  if (n == 0) {
    push(path.points[0], path.widths[0], path.alphas[0], 0, 0.0f);
    return;
  }
  push(path.points[0], path.widths[0], path.alphas[0], 0, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    Cubic c = path.segment(i);
    const float* w = &path.widths[3 * i];
    const float* a = &path.alphas[3 * i];
    bool ok = finite(c.p[0]) && finite(c.p[1]) && finite(c.p[2]) && finite(c.p[3]);
    if (!ok) {
      push(c.p[3], w[3], a[3], std::uint32_t(i), 1.0f);
      continue;
    }
    int steps = flattenSteps(c, w, toleranceScene);
    PowerCubic pc(c);
    bool constantAlpha = a[0] == a[1] && a[1] == a[2] && a[2] == a[3];
    for (int k = 1; k < steps; ++k) {
      double t = double(k) / steps;
      float alpha = constantAlpha ? a[0] : float(bernstein3(a[0], a[1], a[2], a[3], t));
      push(pc.at(t), float(bernstein3(w[0], w[1], w[2], w[3], t)), alpha, std::uint32_t(i), float(t));
    }
    push(c.p[3], w[3], a[3], std::uint32_t(i), 1.0f);  // exactly the end point, shared with the next
  }
}

}  // namespace ink
