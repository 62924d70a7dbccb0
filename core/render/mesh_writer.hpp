#pragma once
// Appends vertices and triangles to a vertex/index array pair. `base` is the index the pair's
// first vertex will have in the final mesh (when the pair is spliced onto a longer one).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/geom/vec2.hpp"
#include "core/render/render_data.hpp"

namespace ink {

struct MeshWriter {
  std::vector<InkVertex>& vertices;
  std::vector<std::uint32_t>& indices;
  std::uint32_t base = 0;

  /// A vertex without an edge of its own (fills, overlay): fully covered.
  std::uint32_t vertex(Vec2 at, Vec2 extrudeDevicePx, std::uint32_t rgba) {
    vertices.push_back({float(at.x), float(at.y), float(extrudeDevicePx.x), float(extrudeDevicePx.y), kNoEdge, 0.0f, rgba});
    return base + std::uint32_t(vertices.size() - 1);
  }
  /// A stroke vertex: `halfWidth` of its cross-section in scene px, `side` across it (-1..1).
  std::uint32_t edgeVertex(Vec2 at, Vec2 extrudeDevicePx, std::uint32_t rgba, float halfWidth, float side) {
    vertices.push_back({float(at.x), float(at.y), float(extrudeDevicePx.x), float(extrudeDevicePx.y), halfWidth, side, rgba});
    return base + std::uint32_t(vertices.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const std::uint32_t t[3] = {a, b, c};
    indices.insert(indices.end(), t, t + 3);
  }
  /// Quad a-b-c-d in order around its boundary.
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    const std::uint32_t t[6] = {a, b, c, a, c, d};
    indices.insert(indices.end(), t, t + 6);
  }
  /// Makes room for `v` more vertices and `i` more indices without reallocating on the way.
  /// Capacity grows by half again, never to the exact size: reserve() alone would copy the
  /// whole array at every small growth.
  void makeRoom(std::size_t v, std::size_t i) {
    grow(vertices, v);
    grow(indices, i);
  }
  template <class T>
  static void grow(std::vector<T>& a, std::size_t extra) {
    std::size_t need = a.size() + extra;
    if (need > a.capacity()) a.reserve(std::max(need, a.capacity() + a.capacity() / 2));
  }
  /// Several triangles at once (one capacity check instead of one per index).
  template <std::size_t N>
  void triangles(const std::uint32_t (&t)[N]) {
    indices.insert(indices.end(), t, t + N);
  }
};

}  // namespace ink
