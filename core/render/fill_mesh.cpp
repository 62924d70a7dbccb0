#include "core/render/fill_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/render/mesh_room.hpp"

namespace ink {

namespace {

using Edge = FillScratch::Edge;
using Active = FillScratch::Active;

double xAt(const Edge& e, double y) {
  if (y <= e.y0) return e.x0;
  if (y >= e.y1) return e.x1;
  return e.x0 + (e.x1 - e.x0) * ((y - e.y0) / (e.y1 - e.y0));
}

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void collectEdges(const std::vector<std::vector<Vec2>>& rings, std::size_t stride, std::vector<Edge>& edges,
                  std::vector<Vec2>& pts) {
  edges.clear();
  for (const auto& ring : rings) {
    pts.clear();
    for (std::size_t i = 0; i < ring.size(); i += stride)
      if (finite(ring[i])) pts.push_back(ring[i]);
    if (pts.size() < 3) continue;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      Vec2 a = pts[i], b = pts[(i + 1) % pts.size()];
      if (a.y == b.y) continue;  // horizontal edges bound no slab
      if (a.y < b.y)
        edges.push_back({a.x, a.y, b.x, b.y});
      else
        edges.push_back({b.x, b.y, a.x, a.y});
    }
  }
}

// Where edges a and b (both spanning [y, yTop]) cross, if they swap order before yTop.
double crossingY(const Edge& a, const Edge& b, double y, double yTop) {
  double da0 = xAt(a, y) - xAt(b, y), da1 = xAt(a, yTop) - xAt(b, yTop);
  if (da0 == da1) return yTop;
  double s = da0 / (da0 - da1);
  return y + (yTop - y) * std::clamp(s, 0.0, 1.0);
}

// Sweeps the slabs bottom to top. Gives up (returning false) once more than `workBudget`
// edge-in-slab visits were needed: the slab method can cost edges x slabs on wound shapes.
bool sweep(FillScratch& scratch, std::uint32_t rgba, MeshWriter& out, std::size_t workBudget,
           std::size_t& trapezoids) {
  trapezoids = 0;
  std::vector<Edge>& edges = scratch.edges;
  if (edges.size() < 2) return true;
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) { return a.y0 < b.y0; });
  std::vector<double>& ys = scratch.ys;
  ys.clear();
  for (const Edge& e : edges) {
    ys.push_back(e.y0);
    ys.push_back(e.y1);
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());

  // Crossing cuts are bounded too: past the budget a slab is paired by its midline order.
  std::size_t cutBudget = 8 * edges.size() + 4096;
  std::size_t next = 0, work = 0;
  MeshRoom room(out);  // closed on return, before a budget's retry trims the arrays
  std::vector<const Edge*>& live = scratch.live;
  std::vector<Active>& act = scratch.active;
  live.clear();
  for (std::size_t s = 0; s + 1 < ys.size(); ++s) {
    const double yBottom = ys[s], yEnd = ys[s + 1];
    live.erase(std::remove_if(live.begin(), live.end(), [&](const Edge* e) { return e->y1 <= yBottom; }), live.end());
    while (next < edges.size() && edges[next].y0 <= yBottom) live.push_back(&edges[next++]);
    if (live.size() < 2) continue;
    double y = yBottom;
    while (y < yEnd) {
      work += live.size();
      if (work > workBudget) return false;
      act.clear();
      for (const Edge* e : live) act.push_back({e, xAt(*e, y), xAt(*e, yEnd)});
      std::sort(act.begin(), act.end(), [](const Active& a, const Active& b) {
        return a.xLow != b.xLow ? a.xLow < b.xLow : a.xHigh < b.xHigh;
      });
      // The first crossing above y is between neighbours in this order.
      double yTop = yEnd;
      if (cutBudget > 0) {
        for (std::size_t k = 0; k + 1 < act.size(); ++k)
          if (act[k].xHigh > act[k + 1].xHigh) yTop = std::min(yTop, crossingY(*act[k].e, *act[k + 1].e, y, yEnd));
        double minStep = 1e-9 * (1.0 + std::abs(y));
        if (yTop < yEnd) {
          --cutBudget;
          yTop = std::min(yEnd, std::max(yTop, y + minStep));
        }
      }
      if (yTop < yEnd || cutBudget == 0) {
        double yMid = 0.5 * (y + yTop);
        for (Active& a : act) a.xHigh = xAt(*a.e, yTop);
        std::sort(act.begin(), act.end(), [&](const Active& a, const Active& b) { return xAt(*a.e, yMid) < xAt(*b.e, yMid); });
        for (Active& a : act) a.xLow = xAt(*a.e, y);
      }
      for (std::size_t k = 0; k + 1 < act.size(); k += 2) {
        const Active &l = act[k], &r = act[k + 1];
        if (r.xLow - l.xLow <= 0 && r.xHigh - l.xHigh <= 0) continue;
        room.ensure(4, 6);
        std::uint32_t a = room.vertex({l.xLow, y}, rgba);
        std::uint32_t b = room.vertex({r.xLow, y}, rgba);
        std::uint32_t c = room.vertex({r.xHigh, yTop}, rgba);
        std::uint32_t d = room.vertex({l.xHigh, yTop}, rgba);
        room.quad(a, b, c, d);
        ++trapezoids;
      }
      y = yTop;
    }
  }
  return true;
}

}  // namespace

std::size_t appendEvenOddFill(const std::vector<std::vector<Vec2>>& rings, std::uint32_t rgba, MeshWriter& out) {
  FillScratch scratch;
  return appendEvenOddFill(rings, rgba, out, scratch);
}

std::size_t appendEvenOddFill(const std::vector<std::vector<Vec2>>& rings, std::uint32_t rgba, MeshWriter& out,
                              FillScratch& scratch) {
  std::size_t total = 0;
  for (const auto& r : rings) total += r.size();
  std::size_t stride = total > kMaxFillEdges ? (total + kMaxFillEdges - 1) / kMaxFillEdges : 1;
  const std::size_t vertices0 = out.vertices.size(), indices0 = out.indices.size();
  for (;;) {
    collectEdges(rings, stride, scratch.edges, scratch.points);
    bool last = scratch.edges.size() <= 64;
    std::size_t trapezoids = 0;
    if (sweep(scratch, rgba, out, last ? SIZE_MAX : kMaxFillWork, trapezoids)) return trapezoids;
    // Too wound for the budget: start again from a thinner outline.
    out.vertices.resize(vertices0);
    out.indices.resize(indices0);
    stride *= 2;
  }
}

}  // namespace ink
