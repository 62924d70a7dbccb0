#include "core/group/point_selection.hpp"
// Picking by lasso and box. The lasso is cut into horizontal bands, each listing the edges that
// cross it, so a point is tested against the few edges of its band instead of the whole
// outline: a hand-drawn lasso has hundreds of samples, a drawing ~100,000 control points.
#include <algorithm>
#include <cmath>

namespace ink {

namespace {

// Points on the outline (within this distance, scene px) count as inside.
constexpr double kOnOutline = 1e-9;

struct Box {
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  void grow(Vec2 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  bool holds(Vec2 p) const { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; }
  bool meets(const Box& o) const { return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y; }
};

Box boxOf(const std::vector<Vec2>& points) {
  Box b;
  for (Vec2 p : points) b.grow(p);
  return b;
}

// One edge of the lasso, prepared so a point costs no division: x along the edge at height y
// is x0 + (y - y0) * slope.
struct Edge {
  double x0, y0, y1, yLow, yHigh, slope, xLow, xHigh, reach;
  bool flat;  // horizontal: only the outline test applies
  Edge(Vec2 a, Vec2 b)
      : x0(a.x), y0(a.y), y1(b.y), yLow(std::min(a.y, b.y)), yHigh(std::max(a.y, b.y)),
        slope(a.y == b.y ? 0 : (b.x - a.x) / (b.y - a.y)), xLow(std::min(a.x, b.x)),
        xHigh(std::max(a.x, b.x)), reach(kOnOutline * std::sqrt(1 + slope * slope)), flat(a.y == b.y) {}

  // Counts a crossing of the ray from p to +x (half-open in y, so a corner counts once) into
  // `inside`; true when p lies on the edge.
  bool cross(Vec2 p, bool& inside) const {
    if (p.y < yLow - kOnOutline || p.y > yHigh + kOnOutline) return false;
    if (flat) return p.x >= xLow - kOnOutline && p.x <= xHigh + kOnOutline;
    const double x = x0 + (std::clamp(p.y, yLow, yHigh) - y0) * slope;
    if (std::abs(p.x - x) <= reach) return true;
    if ((y0 > p.y) != (y1 > p.y) && p.x < x) inside = !inside;
    return false;
  }
};

// The lasso's edges sorted into horizontal bands of its box.
class BandedLasso {
 public:
  explicit BandedLasso(std::span<const Vec2> outline) {
    for (Vec2 p : outline) box_.grow(p);
    const std::size_t n = outline.size();
    bands_ = std::clamp<std::size_t>(n, 1, 4096);
    scale_ = double(bands_) / (box_.hi.y - box_.lo.y);
    firstEdge_.assign(bands_ + 1, 0);
    // Two passes: count the edges per band, then fill (one flat array, no per-band vectors).
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::uint32_t> next(firstEdge_.begin(), firstEdge_.end() - 1);
      for (std::size_t i = 0; i < n; ++i) {
        auto [b0, b1] = bandsOf(outline[i], outline[(i + 1) % n]);
        for (std::size_t b = b0; b <= b1; ++b) {
          if (pass == 0) ++firstEdge_[b + 1];
          else edges_[next[b]++] = Edge(outline[i], outline[(i + 1) % n]);
        }
      }
      if (pass == 0) {
        for (std::size_t b = 0; b < bands_; ++b) firstEdge_[b + 1] += firstEdge_[b];
        edges_.resize(firstEdge_[bands_], Edge({0, 0}, {0, 0}));
      }
    }
  }

  const Box& box() const { return box_; }

  // Even-odd rule by crossings of a ray to +x; points on the outline are inside.
  bool holds(Vec2 p) const {
    if (!box_.holds(p)) return false;
    const std::size_t band = bandOf(p.y);
    bool inside = false;
    for (std::uint32_t k = firstEdge_[band]; k < firstEdge_[band + 1]; ++k) {
      if (edges_[k].cross(p, inside)) return true;
    }
    return inside;
  }

 private:
  std::size_t bandOf(double y) const {
    double b = std::floor((y - box_.lo.y) * scale_);
    return std::size_t(std::clamp(b, 0.0, double(bands_ - 1)));
  }
  std::pair<std::size_t, std::size_t> bandsOf(Vec2 a, Vec2 b) const {
    return {bandOf(std::min(a.y, b.y)), bandOf(std::max(a.y, b.y))};
  }

  Box box_;
  std::size_t bands_ = 1;
  double scale_ = 1;
  std::vector<std::uint32_t> firstEdge_;
  std::vector<Edge> edges_;
};

// A lasso encloses nothing when it has under three corners, a coordinate that is not finite,
// or all corners on one line.
bool enclosesNothing(std::span<const Vec2> lasso) {
  if (lasso.size() < 3) return true;
  Box b;
  for (Vec2 p : lasso) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return true;
    b.grow(p);
  }
  if (b.hi.x == b.lo.x || b.hi.y == b.lo.y) return true;
  Vec2 far = lasso[0];
  for (Vec2 p : lasso)
    if (lengthSquared(p - lasso[0]) > lengthSquared(far - lasso[0])) far = p;
  const Vec2 dir = far - lasso[0];
  const double tolerance = 1e-12 * lengthSquared(dir);
  for (Vec2 p : lasso)
    if (std::abs(cross(dir, p - lasso[0])) > tolerance) return false;
  return true;
}

template <class Inside>
PointPick pickWhere(const std::vector<Stroke>& drawing, const Box& region, Inside inside) {
  PointPick pick;
  for (const Stroke& s : drawing) {
    if (!s.visible || s.path.empty() || !region.meets(boxOf(s.path.points))) continue;
    PickedPoints picked{s.id, {}};
    for (std::size_t i = 0; i < s.path.points.size(); ++i)
      if (inside(s.path.points[i])) picked.indices.push_back(std::uint32_t(i));
    if (!picked.indices.empty()) pick.push_back(std::move(picked));
  }
  return pick;
}

}  // namespace

PointPick pickInLasso(const std::vector<Stroke>& drawing, std::span<const Vec2> lasso) {
  if (enclosesNothing(lasso)) return {};
  const BandedLasso banded(lasso);
  return pickWhere(drawing, banded.box(), [&](Vec2 p) { return banded.holds(p); });
}

PointPick pickInBox(const std::vector<Stroke>& drawing, Vec2 a, Vec2 b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return {};
  Box box;
  box.grow(a), box.grow(b);
  return pickWhere(drawing, box, [&](Vec2 p) { return box.holds(p); });
}

std::size_t pointCount(const PointPick& pick) {
  std::size_t n = 0;
  for (const PickedPoints& p : pick) n += p.indices.size();
  return n;
}

}  // namespace ink
