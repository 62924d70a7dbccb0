#pragma once
// Small builders of paths and strokes for the render tests, and measurements of meshes.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/render/render_data.hpp"
#include "core/stroke/stroke.hpp"

namespace ink::test {

/// A straight segment from a to b as a cubic, widths w0 -> w1 varying linearly.
inline StrokePath linePath(Vec2 a, Vec2 b, float w0, float w1, float alpha0 = 1, float alpha1 = 1) {
  StrokePath p;
  float w[4] = {w0, w0 + (w1 - w0) / 3, w0 + 2 * (w1 - w0) / 3, w1};
  float al[4] = {alpha0, alpha0 + (alpha1 - alpha0) / 3, alpha0 + 2 * (alpha1 - alpha0) / 3, alpha1};
  p.append({{a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b}}, w, al);
  return p;
}

/// A closed polygon of straight cubic segments through `corners`, constant width.
inline StrokePath polygonPath(const std::vector<Vec2>& corners, float width) {
  StrokePath p;
  float w[4] = {width, width, width, width}, al[4] = {1, 1, 1, 1};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    Vec2 a = corners[i], b = corners[(i + 1) % corners.size()];
    p.append({{a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b}}, w, al);
  }
  return p;
}

inline StrokePath curvePath(Vec2 origin, float width) {
  StrokePath p;
  float w[4] = {width, width, width, width}, al[4] = {1, 1, 1, 1};
  p.append({{origin, origin + Vec2{30, -60}, origin + Vec2{90, 60}, origin + Vec2{120, 0}}}, w, al);
  p.append({{origin + Vec2{120, 0}, origin + Vec2{150, -60}, origin + Vec2{200, -20}, origin + Vec2{220, 40}}}, w, al);
  return p;
}

inline StrokePath dotPath(Vec2 at, float width) {
  StrokePath p;
  p.points = {at};
  p.widths = {width};
  p.alphas = {1};
  return p;
}

/// The triangles the frame's commands draw from `mesh`, in drawing order, three vertices each
/// (degenerate ones, all three indices alike, left out): what the GPU draws, however the
/// mesh's arrays are laid out.
inline std::vector<InkVertex> drawnTriangles(const RenderFrame& f, MeshId mesh) {
  const Mesh& m = mesh == MeshId::Document ? f.document : mesh == MeshId::Live ? f.live : f.overlay;
  std::vector<InkVertex> out;
  for (const DrawCommand& c : f.commands) {
    if (c.isBrush() || c.mesh != mesh) continue;
    for (std::size_t k = c.firstIndex; k + 2 < std::size_t(c.firstIndex) + c.indexCount; k += 3) {
      const std::uint32_t a = m.indices[k], b = m.indices[k + 1], d = m.indices[k + 2];
      if (a == b && b == d) continue;
      out.insert(out.end(), {m.vertices[a], m.vertices[b], m.vertices[d]});
    }
  }
  return out;
}

inline Stroke strokeOf(StrokePath path, Rgba colour = {0, 0, 0, 1}) {
  Stroke s;
  s.path = std::move(path);
  s.style.color = colour;
  return s;
}

inline Stroke filledSquare(Vec2 lo, double side, Rgba fill) {
  Stroke s = strokeOf(polygonPath({lo, lo + Vec2{side, 0}, lo + Vec2{side, side}, lo + Vec2{0, side}}, 2));
  s.closed = true;
  s.style.fill = fill;
  return s;
}

inline double triangleArea(const InkVertex& a, const InkVertex& b, const InkVertex& c) {
  return 0.5 * std::abs(double(b.x - a.x) * double(c.y - a.y) - double(c.x - a.x) * double(b.y - a.y));
}

/// Total area of the triangles whose first vertex has colour `rgba`, in scene px² (positions
/// only: fills have no extrusion).
inline double areaOfColour(const std::vector<InkVertex>& v, const std::vector<std::uint32_t>& idx, std::uint32_t rgba) {
  double area = 0;
  for (std::size_t k = 0; k + 2 < idx.size(); k += 3)
    if (v[idx[k]].rgba == rgba) area += triangleArea(v[idx[k]], v[idx[k + 1]], v[idx[k + 2]]);
  return area;
}

inline std::uint8_t alphaOf(std::uint32_t rgba) { return std::uint8_t(rgba >> 24); }

/// What the GL backend's shaders draw at scene point `q` when the view has `devicePxPerScenePx`:
/// the alpha of every triangle covering q, blended one over the other in drawing order
/// (premultiplied "over"), 0..1. Pick q off the triangles' shared edges.
inline double inkAlphaAt(const std::vector<InkVertex>& v, const std::vector<std::uint32_t>& idx, Vec2 q,
                         double devicePxPerScenePx) {
  double total = 0;
  auto placed = [&](const InkVertex& x) {
    return Vec2{x.x + x.extrudeX / devicePxPerScenePx, x.y + x.extrudeY / devicePxPerScenePx};
  };
  for (std::size_t k = 0; k + 2 < idx.size(); k += 3) {
    const InkVertex* t[3] = {&v[idx[k]], &v[idx[k + 1]], &v[idx[k + 2]]};
    Vec2 a = placed(*t[0]), b = placed(*t[1]), c = placed(*t[2]);
    double d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(d) < 1e-12) continue;
    double l1 = ((q.x - a.x) * (c.y - a.y) - (c.x - a.x) * (q.y - a.y)) / d;
    double l2 = ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / d;
    double l0 = 1 - l1 - l2;
    if (l0 < 0 || l1 < 0 || l2 < 0) continue;
    const double w[3] = {l0, l1, l2};
    double alpha = 0, edge = 0, across = 0;
    for (int i = 0; i < 3; ++i) {
      double e = t[i]->halfWidth < 0 ? 1.0 : t[i]->halfWidth * devicePxPerScenePx + 0.5;
      alpha += w[i] * alphaOf(t[i]->rgba) / 255.0;
      edge += w[i] * e;
      across += w[i] * t[i]->side * e;
    }
    double a0 = alpha * std::clamp(edge - std::abs(across), 0.0, 1.0);
    total = a0 + total * (1 - a0);
  }
  return total;
}

}  // namespace ink::test
