#include "core/render/overlay_mesh.hpp"

#include "core/render/fill_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/render/ink_colour.hpp"

namespace ink {

namespace {

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
Vec2 perp(Vec2 d) { return {-d.y, d.x}; }

// An open polyline of constant device half-width `hw`, with a feather on both sides.
void polyline(const std::vector<Vec2>& pts, double hw, std::uint32_t rgba, MeshWriter& out) {
  if (pts.size() < 2) return;
  std::uint32_t body = hw < 0.5 ? scalePremultiplied(rgba, float(2.0 * hw)) : rgba;
  double inner = std::max(hw - 0.5, 0.0), outer = std::max(hw + 0.5, 1.0);
  std::uint32_t prev[4] = {};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    Vec2 din = i > 0 ? pts[i] - pts[i - 1] : pts[1] - pts[0];
    Vec2 dout = i + 1 < pts.size() ? pts[i + 1] - pts[i] : din;
    din /= std::max(glm::length(din), 1e-300);
    dout /= std::max(glm::length(dout), 1e-300);
    Vec2 n = perp(din) + perp(dout);
    double len = glm::length(n);
    n = len > 1e-9 ? n / len : perp(dout);
    n *= 1.0 / std::max(glm::dot(n, perp(dout)), 0.5);  // mitre, limited
    std::uint32_t cur[4] = {out.vertex(pts[i], n * outer, 0), out.vertex(pts[i], n * inner, body),
                            out.vertex(pts[i], -n * inner, body), out.vertex(pts[i], -n * outer, 0)};
    if (i > 0)
      for (int k = 0; k < 3; ++k) out.quad(prev[k], prev[k + 1], cur[k + 1], cur[k]);
    std::copy(cur, cur + 4, prev);
  }
}

// Splits a polyline into dashes of constant length on screen. The dash state is carried
// explicitly (not recomputed by fmod) so rounding can never stall the walk.
void dashed(const std::vector<Vec2>& pts, double zoom, double hw, std::uint32_t rgba, MeshWriter& out) {
  const double on = kDashCssPx / zoom, off = kDashGapCssPx / zoom;
  std::vector<Vec2> dash;
  bool drawing = true;
  double left = on;  // scene px left in the current dash or gap
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    Vec2 a = pts[i], b = pts[i + 1];
    double len = glm::length(b - a), s = 0;
    if (!(len > 0)) continue;
    if (drawing && dash.empty()) dash.push_back(a);
    while (len - s > left) {
      s += left;
      Vec2 p = a + (b - a) * (s / len);
      if (drawing) {
        dash.push_back(p);
        polyline(dash, hw, rgba, out);
        dash.clear();
      } else {
        dash.push_back(p);
      }
      drawing = !drawing;
      left = drawing ? on : off;
    }
    left -= len - s;
    if (drawing) dash.push_back(b);
  }
  if (drawing) polyline(dash, hw, rgba, out);
}

// A convex shape around `at` with corner directions `dirs` at device radius r (feathered).
void shape(Vec2 at, const std::vector<Vec2>& dirs, double r, std::uint32_t rgba, MeshWriter& out) {
  std::uint32_t centre = out.vertex(at, {0, 0}, rgba);
  std::vector<std::uint32_t> ring;
  for (Vec2 u : dirs) {
    ring.push_back(out.vertex(at, u * std::max(r - 0.5, 0.0), rgba));
    ring.push_back(out.vertex(at, u * (r + 0.5), 0));
  }
  std::size_t k = dirs.size();
  for (std::size_t i = 0; i < k; ++i) {
    std::size_t j = (i + 1) % k;
    out.triangle(centre, ring[2 * i], ring[2 * j]);
    out.quad(ring[2 * i], ring[2 * i + 1], ring[2 * j + 1], ring[2 * j]);
  }
}

std::vector<Vec2> directions(HandleShape s) {
  std::vector<Vec2> d;
  // Square corners sit on the diagonals, so the square's half-side is the handle's radius.
  if (s == HandleShape::Circle) {
    for (int i = 0; i < 24; ++i) d.push_back({std::cos(i * std::numbers::pi / 12), std::sin(i * std::numbers::pi / 12)});
  } else if (s == HandleShape::Square) {
    for (Vec2 c : {Vec2{1, 1}, Vec2{-1, 1}, Vec2{-1, -1}, Vec2{1, -1}}) d.push_back(c);
  } else {
    for (Vec2 c : {Vec2{1, 0}, Vec2{0, 1}, Vec2{-1, 0}, Vec2{0, -1}}) d.push_back(c);
  }
  return d;
}

}  // namespace

void appendOverlay(const Overlay& overlay, const View& view, MeshWriter& out) {
  double dpr = view.devicePixelRatio > 0 && std::isfinite(view.devicePixelRatio) ? view.devicePixelRatio : 1.0;
  double zoom = view.zoom > 0 && std::isfinite(view.zoom) ? view.zoom : 1.0;
  for (const OverlayShade& s : overlay.shades) appendEvenOddFill(s.rings, packPremultiplied(s.color), out);
  std::vector<Vec2> pts;
  for (const OverlayLine& line : overlay.lines) {
    pts.clear();
    for (Vec2 p : line.points)
      if (finite(p) && (pts.empty() || p != pts.back())) pts.push_back(p);
    if (line.closed && pts.size() > 2) pts.push_back(pts.front());
    double hw = 0.5 * std::clamp(double(line.widthPx), 0.0, 64.0) * dpr;
    std::uint32_t rgba = packPremultiplied(line.color);
    if (line.dashed)
      dashed(pts, zoom, hw, rgba, out);
    else
      polyline(pts, hw, rgba, out);
  }
  for (const OverlayHandle& h : overlay.handles) {
    if (!finite(h.at)) continue;
    double r = 0.5 * std::clamp(double(h.sizePx), 1.0, 64.0) * dpr;
    std::vector<Vec2> dirs = directions(h.shape);
    // A coloured shape with a white middle, readable on ink and on paper.
    shape(h.at, dirs, r, packPremultiplied(h.color), out);
    shape(h.at, dirs, std::max(r - 1.5 * dpr, 0.5), packPremultiplied({1, 1, 1, 1}), out);
  }
}

}  // namespace ink
