#pragma once
// Fills of closed strokes: the even-odd region of a set of rings (a stroke's centre line and
// the closed strokes inside it), triangulated on the CPU by slab decomposition.
#include <cstdint>
#include <vector>

#include "core/render/mesh_writer.hpp"

namespace ink {

/// Rings with more edges than this in total are thinned (every k-th point kept) first, so a
/// fill costs at most a few milliseconds whatever was drawn.
inline constexpr std::size_t kMaxFillEdges = 4096;
/// Edge visits of the sweep allowed for one fill (bounds both time and output on wound shapes
/// such as tight spirals, which get thinned further until they fit).
inline constexpr std::size_t kMaxFillWork = 1u << 20;

/// Triangulates the even-odd interior of `rings` (each implicitly closed, scene px; rings may
/// self-intersect and cross each other) into trapezoids of colour `rgba` (premultiplied).
/// The plane is cut into horizontal slabs at every vertex and every edge-edge crossing; within a
/// slab the crossing edges, sorted by x, pair up into trapezoids. Non-finite points are dropped;
/// degenerate rings add nothing. Returns the number of trapezoids emitted.
std::size_t appendEvenOddFill(const std::vector<std::vector<Vec2>>& rings, std::uint32_t rgba, MeshWriter& out);

/// The sweep's working memory, kept by a caller that fills many strokes (a frame of foliage
/// fills thousands): its arrays keep their capacity between fills.
struct FillScratch {
  struct Edge {
    double x0, y0, x1, y1;  // y0 < y1
  };
  struct Active {
    const Edge* e;
    double xLow, xHigh;  // x at the bottom and top of the current slab
  };
  std::vector<Edge> edges;
  std::vector<Vec2> points;
  std::vector<double> ys;
  std::vector<const Edge*> live;
  std::vector<Active> active;
};

/// The same with the caller's working memory.
std::size_t appendEvenOddFill(const std::vector<std::vector<Vec2>>& rings, std::uint32_t rgba, MeshWriter& out,
                              FillScratch& scratch);

}  // namespace ink
