#include "core/render/stroke_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/render/ink_colour.hpp"
#include "core/render/mesh_room.hpp"
#include "core/render/outline_walk.hpp"
#include "core/render/stroke_rewrite.hpp"

namespace ink {

namespace {

Vec2 perp(Vec2 d) { return {-d.y, d.x}; }

class OutlineWriter {
 public:
  OutlineWriter(const Rgba& colour, const TessellationScale& scale, MeshRoom& out)
      : colour_(packPremultiplied(colour)), scale_(scale), out_(out) {}

  // A cross-section at p with unit normal n, both sides scaled by `miter`: one vertex on each
  // rim (the fragment shader anti-aliases across it, see InkVertex).
  struct Section {
    std::uint32_t left, right;
  };

  Section section(const FlatPoint& p, Vec2 n, double miter) { return {rim(p, n * miter, 1), rim(p, -n * miter, -1)}; }

  // Room for what one point of the walk writes besides its arc: two sections and a quad.
  void roomForPoint() { out_.ensure(4, 6); }

  // One quad from rim to rim.
  void connect(const Section& a, const Section& b) { out_.quad(a.left, a.right, b.right, b.left); }

  // A fan around p from direction u0 turning by `sweep` radians between the rims `first` and
  // `last`, all on one `side` (a triangle whose rims had opposite sides would be covered along
  // its outer chord).
  void arc(const FlatPoint& p, Vec2 u0, double sweep, std::uint32_t first, std::uint32_t last, float side) {
    int steps = arcSteps(p, std::abs(sweep), 2);
    out_.ensure(std::size_t(steps) + 2, 3 * std::size_t(steps));  // centre, rims, a copy of `last`
    std::uint32_t centre = centreOf(p);
    Vec2 u = u0;
    const double c = std::cos(sweep / steps), s = std::sin(sweep / steps);
    std::uint32_t prev = onSide(first, side);
    for (int k = 1; k <= steps; ++k) {
      u = {c * u.x - s * u.y, s * u.x + c * u.y};
      std::uint32_t next = k == steps ? onSide(last, side) : rim(p, u, side);
      out_.triangle(centre, prev, next);
      prev = next;
    }
  }

  void dot(const FlatPoint& p) {
    int steps = arcSteps(p, 2.0 * std::numbers::pi, 8);
    out_.ensure(std::size_t(steps) + 1, 3 * std::size_t(steps));
    std::uint32_t centre = centreOf(p);
    std::uint32_t first = rim(p, {1, 0}, 1);
    std::uint32_t prev = first;
    for (int k = 1; k <= steps; ++k) {
      double a = 2.0 * std::numbers::pi * k / steps;
      std::uint32_t next = k == steps ? first : rim(p, {std::cos(a), std::sin(a)}, 1);
      out_.triangle(centre, prev, next);
      prev = next;
    }
  }

 private:
  // Hairlines (narrower than one device px) are drawn half a device px wide either side, which
  // with the ramp makes a tent one device px to either side of the centre; their coverage is in
  // the alpha.
  float halfWidthOf(const FlatPoint& p) const {
    return std::max(p.halfWidth, float(0.5 / scale_.devicePxPerScenePx));
  }

  // Memoised per point: each point makes several vertices.
  std::uint32_t bodyColour(const FlatPoint& p) {
    if (&p == lastPoint_) return lastColour_;
    double hd = p.halfWidth * scale_.devicePxPerScenePx;
    float coverage = hd < 0.5 ? float(2.0 * hd) : 1.0f;
    lastPoint_ = &p;
    lastColour_ = scalePremultiplied(colour_, p.alpha * coverage);
    return lastColour_;
  }

  // `u` is the outward direction (unit, or longer for a mitre): the vertex sits on the true
  // outline and is pushed out by half a device px, where the coverage ramp ends.
  std::uint32_t rim(const FlatPoint& p, Vec2 u, float side) {
    float h = halfWidthOf(p);
    return out_.edgeVertex(p.at + u * double(h), 0.5 * u, bodyColour(p), h, side);
  }

  std::uint32_t centreOf(const FlatPoint& p) { return out_.edgeVertex(p.at, {0, 0}, bodyColour(p), halfWidthOf(p), 0); }

  // The rim vertex `v`, or a copy of it on `side`.
  std::uint32_t onSide(std::uint32_t v, float side) {
    return out_.sideOf(v) == side ? v : out_.copyOnSide(v, side);
  }

  int arcSteps(const FlatPoint& p, double sweep, int minSteps) const {
    double radius = halfWidthOf(p) + 0.5 / scale_.devicePxPerScenePx;
    double tol = scale_.toleranceScene();
    double x = tol / radius;  // chord sagitta r (1 - cos(step / 2)) = tol
    double step = x >= 1 ? std::numbers::pi / 2 : 2.0 * (x < 0.1 ? std::sqrt(2.0 * x) : std::acos(1.0 - x));
    int steps = std::clamp(int(std::ceil(sweep / step)), minSteps, 96);
    return steps + (steps & 1);  // even, so a cap's tip lies exactly on the stroke's axis
  }

  std::uint32_t colour_;
  const FlatPoint* lastPoint_ = nullptr;
  std::uint32_t lastColour_ = 0;
  TessellationScale scale_;
  MeshRoom& out_;
};

}  // namespace

void appendStrokeOutline(const StrokePath& path, bool closed, const Rgba& colour, const TessellationScale& scale,
                         MeshWriter& out, std::vector<FlatPoint>& pts) {
  if (!(scale.devicePxPerScenePx > 0) || !std::isfinite(scale.devicePxPerScenePx)) return;
  flattenPath(path, scale.toleranceScene(), pts);
  appendFlatOutline(pts, closed, colour, scale, out);
}

namespace {

// The outline into a room opened `over` the arrays (stroke_rewrite.hpp) or after them. One copy
// of the walk for both (not inlined into each: the app module's size).
[[gnu::noinline]] void writeFlatOutline(std::vector<FlatPoint>& pts, bool closed, const Rgba& colour,
                                        const TessellationScale& scale, MeshWriter& out, bool over) {
  MeshRoom room(out, over);
  OutlineWriter w(colour, scale, room);
  if (pts.size() == 1) {
    w.dot(pts[0]);
    return;
  }
  const OutlineWalk walk = planOutlineWalk(pts, closed, scale.toleranceScene());
  const bool loop = walk.loop, loopCorner = walk.loopCorner;
  const std::size_t m = walk.m, start = walk.start, count = walk.count;
  auto dir = [&](std::size_t i) { return chordDirection(pts, m, i); };
  const double cosCorner = std::cos(kCornerTurnDeg * std::numbers::pi / 180.0);
  auto dirIn = [&](std::size_t i) { return dir((i + m - 1) % m); };
  auto isCorner = [&](std::size_t i) { return glm::dot(dirIn(i), dir(i)) < cosCorner; };
  // Two rim vertices and one quad per point, plus caps and joins: room for the usual stroke at
  // once (sharp corners ask for more as they come, in wasm).
  room.reserve(2 * m + 64, 6 * m + 192);
  OutlineWriter::Section prev{}, first{};
  // Each chord's direction is computed once: `din` carries over as the next point's way in.
  Vec2 din = dir((start + m - 1) % m);
  for (std::size_t j = 0; j < count; ++j) {
    std::size_t i = (start + j) % m;
    const FlatPoint& p = pts[i];
    w.roomForPoint();
    bool openStart = !loop && j == 0, openEnd = !loop && j == m - 1;
    if (openEnd) {
      Vec2 n = perp(din);
      OutlineWriter::Section s = w.section(p, n, 1.0);
      w.connect(prev, s);
      w.arc(p, -n, std::numbers::pi, s.right, s.left, -1);
      continue;
    }
    Vec2 dout = dir(i);
    if (openStart) {
      Vec2 n = perp(dout);
      prev = w.section(p, n, 1.0);
      w.arc(p, n, std::numbers::pi, prev.left, prev.right, 1);
      din = dout;
      continue;
    }
    if (loop && loopCorner && j == 0) {
      prev = first = w.section(p, perp(dout), 1.0);
      din = dout;
      continue;
    }
    if (glm::dot(din, dout) < cosCorner) {
      OutlineWriter::Section endIn = w.section(p, perp(din), 1.0);
      w.connect(prev, endIn);
      OutlineWriter::Section startOut = (loop && j == count - 1) ? first : w.section(p, perp(dout), 1.0);
      double turn = std::atan2(cross(din, dout), glm::dot(din, dout));
      if (turn > 0)
        w.arc(p, -perp(din), turn, endIn.right, startOut.right, -1);
      else
        w.arc(p, perp(din), turn, endIn.left, startOut.left, 1);
      prev = startOut;
      din = dout;
      continue;
    }
    // Smooth: one shared section on the bisector, mitred so both chords keep their width.
    Vec2 nb = perp(din) + perp(dout);
    double len = glm::length(nb);
    nb = len > 1e-12 ? nb / len : perp(dout);
    double miter = 1.0 / std::max(glm::dot(nb, perp(dout)), 0.5);
    OutlineWriter::Section s = w.section(p, nb, miter);
    if (j == 0)
      first = s;
    else
      w.connect(prev, s);
    prev = s;
    din = dout;
  }
  if (loop && !loopCorner) {
    w.roomForPoint();
    w.connect(prev, first);
  }
}

bool drawable(const std::vector<FlatPoint>& pts, const TessellationScale& scale) {
  return scale.devicePxPerScenePx > 0 && std::isfinite(scale.devicePxPerScenePx) && !pts.empty();
}

}  // namespace

void appendFlatOutline(std::vector<FlatPoint>& pts, bool closed, const Rgba& colour,
                       const TessellationScale& scale, MeshWriter& out) {
  if (drawable(pts, scale)) writeFlatOutline(pts, closed, colour, scale, out, false);
}

void rewriteFlatOutline(std::vector<FlatPoint>& pts, bool closed, const Rgba& colour,
                        const TessellationScale& scale, MeshWriter& out) {
  if (drawable(pts, scale)) {
    writeFlatOutline(pts, closed, colour, scale, out, true);
    return;
  }
  out.vertices.clear();
  out.indices.clear();
}

}  // namespace ink
