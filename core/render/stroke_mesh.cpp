#include "core/render/stroke_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/render/ink_colour.hpp"

namespace ink {

namespace {

Vec2 perp(Vec2 d) { return {-d.y, d.x}; }

// One place on the outline: the body vertex (inner edge of the feather) and the feather vertex.
struct Rim {
  std::uint32_t body, feather;
};

class OutlineWriter {
 public:
  OutlineWriter(const Rgba& colour, const TessellationScale& scale, MeshWriter& out)
      : colour_(packPremultiplied(colour)), scale_(scale), out_(out) {}

  // A cross-section at p with unit normal n, both sides scaled by `miter`.
  struct Section {
    Rim left, right;
  };

  Section section(const FlatPoint& p, Vec2 n, double miter) {
    return {rim(p, n * miter), rim(p, -n * miter)};
  }

  // Three quads: left feather, body, right feather.
  void connect(const Section& a, const Section& b) {
    const std::uint32_t lf0 = a.left.feather, lb0 = a.left.body, rb0 = a.right.body, rf0 = a.right.feather;
    const std::uint32_t lf1 = b.left.feather, lb1 = b.left.body, rb1 = b.right.body, rf1 = b.right.feather;
    out_.triangles({lf0, lb0, lb1, lf0, lb1, lf1, lb0, rb0, rb1, lb0, rb1, lb1, rb0, rf0, rf1, rb0, rf1, rb1});
  }

  // A fan around p from direction u0 turning by `sweep` radians, its first and last rims given
  // (or made here when `closeRing` asks for a whole disc).
  void arc(const FlatPoint& p, Vec2 u0, double sweep, Rim first, Rim last) {
    std::uint32_t centre = out_.vertex(p.at, {0, 0}, bodyColour(p));
    int steps = arcSteps(p, std::abs(sweep), 2);
    Vec2 u = u0;
    const double c = std::cos(sweep / steps), s = std::sin(sweep / steps);
    Rim prev = first;
    for (int k = 1; k <= steps; ++k) {
      u = {c * u.x - s * u.y, s * u.x + c * u.y};
      Rim next = k == steps ? last : rim(p, u);
      out_.triangle(centre, prev.body, next.body);
      out_.quad(prev.body, prev.feather, next.feather, next.body);
      prev = next;
    }
  }

  void dot(const FlatPoint& p) {
    std::uint32_t centre = out_.vertex(p.at, {0, 0}, bodyColour(p));
    int steps = arcSteps(p, 2.0 * std::numbers::pi, 8);
    Rim first = rim(p, {1, 0});
    Rim prev = first;
    for (int k = 1; k <= steps; ++k) {
      double a = 2.0 * std::numbers::pi * k / steps;
      Rim next = k == steps ? first : rim(p, {std::cos(a), std::sin(a)});
      out_.triangle(centre, prev.body, next.body);
      out_.quad(prev.body, prev.feather, next.feather, next.body);
      prev = next;
    }
  }

 private:
  double deviceHalfWidth(const FlatPoint& p) const { return p.halfWidth * scale_.devicePxPerScenePx; }

  // Memoised per point: each point makes several rims.
  std::uint32_t bodyColour(const FlatPoint& p) {
    if (&p == lastPoint_) return lastColour_;
    double hd = deviceHalfWidth(p);
    float coverage = hd < 0.5 ? float(2.0 * hd) : 1.0f;
    lastPoint_ = &p;
    lastColour_ = scalePremultiplied(colour_, p.alpha * coverage);
    return lastColour_;
  }

  // `u` is the outward direction (unit, or longer for a mitre).
  Rim rim(const FlatPoint& p, Vec2 u) {
    if (deviceHalfWidth(p) < 0.5) {
      // Hairline: a tent one device px to either side of the centre; coverage is in the alpha.
      return {out_.vertex(p.at, {0, 0}, bodyColour(p)), out_.vertex(p.at, u, 0)};
    }
    Vec2 edge = p.at + u * double(p.halfWidth);
    return {out_.vertex(edge, -0.5 * u, bodyColour(p)), out_.vertex(edge, 0.5 * u, 0)};
  }

  int arcSteps(const FlatPoint& p, double sweep, int minSteps) const {
    double radius = p.halfWidth + 0.5 / scale_.devicePxPerScenePx;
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
  MeshWriter& out_;
};

}  // namespace

void appendStrokeOutline(const StrokePath& path, bool closed, const Rgba& colour, const TessellationScale& scale,
                         MeshWriter& out, std::vector<FlatPoint>& pts) {
  if (!(scale.devicePxPerScenePx > 0) || !std::isfinite(scale.devicePxPerScenePx)) return;
  flattenPath(path, scale.toleranceScene(), pts);
  if (pts.empty()) return;
  OutlineWriter w(colour, scale, out);
  if (pts.size() == 1) {
    w.dot(pts[0]);
    return;
  }
  bool loop = closed && pts.size() >= 4 && glm::length(pts.front().at - pts.back().at) <= 2.0 * scale.toleranceScene();
  if (loop) pts.pop_back();
  const std::size_t m = pts.size();
  // Chord directions; chord i goes from point i to i+1 (wrapping for a loop).
  // (flattening merged coincident points, so chords have a length.)
  auto dir = [&](std::size_t i) {
    Vec2 d = pts[(i + 1) % m].at - pts[i].at;
    double len = glm::length(d);
    return len > 0 ? d / len : Vec2{1, 0};
  };
  const double cosCorner = std::cos(kCornerTurnDeg * std::numbers::pi / 180.0);
  auto dirIn = [&](std::size_t i) { return dir((i + m - 1) % m); };
  auto isCorner = [&](std::size_t i) { return glm::dot(dirIn(i), dir(i)) < cosCorner; };

  // Visiting order: open strokes run end to end; loops start at a corner (so every run
  // begins and ends at one) or, with none, wrap around onto their first section.
  std::size_t start = 0, count = loop ? m + 1 : m;
  bool loopCorner = false;
  if (loop) {
    for (std::size_t i = 0; i < m; ++i)
      if (isCorner(i)) {
        start = i;
        loopCorner = true;
        break;
      }
    if (!loopCorner) count = m;
  }
  OutlineWriter::Section prev{}, first{};
  for (std::size_t j = 0; j < count; ++j) {
    std::size_t i = (start + j) % m;
    const FlatPoint& p = pts[i];
    bool openStart = !loop && j == 0, openEnd = !loop && j == m - 1;
    if (openStart) {
      Vec2 n = perp(dir(0));
      prev = w.section(p, n, 1.0);
      w.arc(p, n, std::numbers::pi, prev.left, prev.right);
      continue;
    }
    if (openEnd) {
      Vec2 n = perp(dir(m - 2));
      OutlineWriter::Section s = w.section(p, n, 1.0);
      w.connect(prev, s);
      w.arc(p, -n, std::numbers::pi, s.right, s.left);
      continue;
    }
    Vec2 din = dirIn(i), dout = dir(i);
    if (loop && loopCorner && j == 0) {
      prev = first = w.section(p, perp(dout), 1.0);
      continue;
    }
    if (isCorner(i)) {
      OutlineWriter::Section endIn = w.section(p, perp(din), 1.0);
      w.connect(prev, endIn);
      OutlineWriter::Section startOut = (loop && j == count - 1) ? first : w.section(p, perp(dout), 1.0);
      double turn = std::atan2(cross(din, dout), glm::dot(din, dout));
      if (turn > 0)
        w.arc(p, -perp(din), turn, endIn.right, startOut.right);
      else
        w.arc(p, perp(din), turn, endIn.left, startOut.left);
      prev = startOut;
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
  }
  if (loop && !loopCorner) w.connect(prev, first);
}

}  // namespace ink
