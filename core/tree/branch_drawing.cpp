#include "core/tree/branch_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include <glm/trigonometric.hpp>

#include "core/tree/branch_placement.hpp"

namespace ink {

namespace {

// Scale by k about `pivot`.
Affine scaleAbout(Vec2 pivot, double k) { return Affine{k, 0, 0, k, {pivot.x * (1 - k), pivot.y * (1 - k)}}; }

void scaleWidths(Stroke& s, double widthScale) {
  const float w = float(widthScale);
  for (float& x : s.path.widths) x *= w;
}

void transform(Stroke& s, const Affine& m, double widthScale) {
  for (Vec2& p : s.path.points) p = m(p);
  scaleWidths(s, widthScale);
}

// A side's control points, foot first.
void sidePoints(const Stroke& s, bool fromTop, std::vector<Vec2>& out) {
  out.assign(s.path.points.begin(), s.path.points.end());
  if (fromTop) std::reverse(out.begin(), out.end());
}

struct Box {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  void add(Vec2 p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  bool valid() const { return hi.x >= lo.x && hi.y >= lo.y && std::isfinite(hi.x - lo.x) && std::isfinite(hi.y - lo.y); }
};

Box boxOf(std::span<const Stroke> strokes) {
  Box b;
  for (const Stroke& s : strokes)
    for (const Vec2& p : s.path.points) b.add(p);
  return b;
}

bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// The picture scale and length of a branch seen; false when it cannot be drawn.
bool drawable(const BranchInView& v) {
  return v.inFront && v.scale > 0 && std::isfinite(v.scale) && finite(v.base) && finite(v.tip);
}

// The placement of an aligned drawing, its lower midpoint `lower` and `height` tall, on the
// branch: the midline onto base to tip exactly, the widths across `across` (its unit direction).
Affine placeOn(const BranchInView& view, Vec2 lower, double height, Vec2 across) {
  const Vec2 along = view.tip - view.base;
  const Vec2 right{-across.y, across.x};
  const double k = height > 0 && std::isfinite(height) ? 1 / height : 0;
  // Columns: the drawing's x axis goes across the branch, its y axis (up is -y) along it.
  Affine m{right.x, -along.x * k, right.y, -along.y * k, {0, 0}};
  m.t = view.base - m(lower);
  return m;
}

void straightSegment(std::vector<Vec2>& points, Vec2 to) {
  const Vec2 from = points.back();
  points.push_back(from + (to - from) / 3.0);
  points.push_back(from + (to - from) * (2.0 / 3.0));
  points.push_back(to);
}

// The same written after `end` (whose last point is the segment's start); returns the new end.
Vec2* straightSegment(Vec2* end, Vec2 to) {
  const Vec2 from = end[-1];
  end[0] = from + (to - from) / 3.0;
  end[1] = from + (to - from) * (2.0 / 3.0);
  end[2] = to;
  return end + 3;
}

}  // namespace

double lineScale(double scale, double pictureScale) {
  if (!(pictureScale > 0) || !std::isfinite(pictureScale)) return 0;
  if (!std::isfinite(scale)) return pictureScale;
  return std::clamp(scale, pictureScale / 3, pictureScale);
}

Vec2 branchDirection(const BranchInView& view) {
  const Vec2 along = view.tip - view.base;
  const double length = glm::length(along);
  if (length > 1e-9 && std::isfinite(length)) return along / length;
  const double r = glm::radians(view.angles.roll);
  return {std::sin(r), -std::cos(r)};
}

double jointFirmness(const BranchInView& view, double length) {
  const double full = 0.35 * length * view.scale;
  const double seen = glm::length(view.tip - view.base);
  if (!(full > 0) || !std::isfinite(full) || !std::isfinite(seen)) return 0;
  const double t = std::min(seen / full, 1.0);
  return t * t * (3 - 2 * t);
}

void drawBranch(const TreeElement& element, const BranchInView& view, BranchWidths widths, DrawnBranch& out,
                std::vector<double>& coords) {
  out.drawn = false;
  out.strokeCount = 0;
  out.anatomy = {};
  if (!element.cache || !drawable(view)) return;
  element.coordsAt(view.angles, coords);
  // The body's points are redrawn from the sides (finishBranch): not blended, unless this
  // drawing lacks a side or the body, when it is placed as drawn and blended whole after all.
  out.strokeCount = element.cache->evaluateInto(coords, DrawingTransform{}, out.strokes, 0, element.body);
  out.anatomy = findAnatomy(element.anatomy, std::span<const Stroke>(out.strokes.data(), out.strokeCount));
  if (element.body != SIZE_MAX && !(out.anatomy.hasSides() && out.anatomy.body >= 0)) {
    out.strokeCount = element.cache->evaluateInto(coords, DrawingTransform{}, out.strokes, 0);
    out.anatomy = findAnatomy(element.anatomy, std::span<const Stroke>(out.strokes.data(), out.strokeCount));
  }
  const std::span<Stroke> drawing(out.strokes.data(), out.strokeCount);
  if (drawing.empty()) return;
  const double targetMean = 0.5 * (widths.lower + widths.upper);
  const Vec2 across = branchDirection(view);

  if (!out.anatomy.hasSides()) {
    // Placed as a whole: its box's bottom centre on the base, top centre on the tip.
    const Box b = boxOf(drawing);
    if (!b.valid()) return;
    const Vec2 lower{0.5 * (b.lo.x + b.hi.x), b.hi.y};
    const double drawnWidth = b.hi.x - b.lo.x, drawnHeight = b.hi.y - b.lo.y;
    const double k = drawnWidth > 0 && targetMean > 0 ? targetMean / drawnWidth : view.scale;
    const Affine m = placeOn(view, lower, k * drawnHeight, across) * scaleAbout(lower, k);
    const double lines = lineScale(k, view.scale);
    for (Stroke& s : drawing) transform(s, m, lines);
    out.drawn = true;
    return;
  }

  BranchSides& sides = out.sides;
  const Stroke& leftStroke = drawing[std::size_t(out.anatomy.left)];
  const Stroke& rightStroke = drawing[std::size_t(out.anatomy.right)];
  sidePoints(leftStroke, out.anatomy.leftFromTop, sides.left);
  sidePoints(rightStroke, out.anatomy.rightFromTop, sides.right);
  const Vec2 lowerMid = 0.5 * (sides.lowerLeft() + sides.lowerRight());
  const Vec2 upperMid = 0.5 * (sides.upperLeft() + sides.upperRight());
  const double drawnMean = 0.5 * (glm::length(sides.lowerRight() - sides.lowerLeft()) +
                                  glm::length(sides.upperRight() - sides.upperLeft()));
  const double k = drawnMean > 0 && std::isfinite(drawnMean) && targetMean > 0 ? targetMean / drawnMean : view.scale;
  // Alignment (a rotation about the lower midpoint) and the drawing scaled to the branch's width.
  const Affine align = scaleAbout(lowerMid, k) * alignBranch(lowerMid, upperMid);
  for (Vec2& p : sides.left) p = align(p);
  for (Vec2& p : sides.right) p = align(p);
  flattenEnds(sides);
  setWidths(sides, align(lowerMid).x, widths.lower, widths.upper);
  const Vec2 foot = 0.5 * (sides.lowerLeft() + sides.lowerRight());
  const Vec2 top = 0.5 * (sides.upperLeft() + sides.upperRight());
  const Affine place = placeOn(view, foot, foot.y - top.y, across);
  for (Vec2& p : sides.left) p = place(p);
  for (Vec2& p : sides.right) p = place(p);
  const Affine whole = place * align;
  const double lines = lineScale(k, view.scale);
  for (std::size_t i = 0; i < drawing.size(); ++i) {
    if (int(i) == out.anatomy.left || int(i) == out.anatomy.right || int(i) == out.anatomy.body) {
      scaleWidths(drawing[i], lines);  // their points come from the sides (finishBranch)
    } else {
      transform(drawing[i], whole, lines);
    }
  }
  out.drawn = true;
}

void finishBranch(DrawnBranch& b) {
  if (!b.drawn || !b.anatomy.hasSides()) return;
  const auto put = [](const std::vector<Vec2>& side, bool fromTop, Stroke& s) {
    if (s.path.points.size() != side.size()) return;  // flattening keeps the count: never
    if (fromTop) std::reverse_copy(side.begin(), side.end(), s.path.points.begin());
    else std::copy(side.begin(), side.end(), s.path.points.begin());
  };
  put(b.sides.left, b.anatomy.leftFromTop, b.strokes[std::size_t(b.anatomy.left)]);
  put(b.sides.right, b.anatomy.rightFromTop, b.strokes[std::size_t(b.anatomy.right)]);
  if (b.anatomy.body < 0) return;
  Stroke& body = b.strokes[std::size_t(b.anatomy.body)];
  double width = 0, alpha = 0;
  for (float w : body.path.widths) width += w;
  for (float a : body.path.alphas) alpha += a;
  const std::size_t n = std::max<std::size_t>(body.path.widths.size(), 1);
  width /= double(n), alpha = body.path.alphas.empty() ? 1 : alpha / double(body.path.alphas.size());
  // Written in place (sized once): up the left side, across the top, down the right, across the foot.
  const std::vector<Vec2>& left = b.sides.left;
  const std::vector<Vec2>& right = b.sides.right;
  std::vector<Vec2>& p = body.path.points;
  p.resize(left.size() + right.size() + 5);
  Vec2* q = std::copy(left.begin(), left.end(), p.data());
  q = straightSegment(q, b.sides.upperRight());
  q = std::reverse_copy(right.begin(), right.end() - 1, q);
  straightSegment(q, b.sides.lowerLeft());
  body.path.widths.assign(p.size(), float(width));
  body.path.alphas.assign(p.size(), float(alpha));
  body.closed = true;
}

void drawFoliage(const TreeElement& element, const BranchInView& view, double branchLength, double foliageScale,
                 DrawnBranch& out, std::vector<double>& coords) {
  out.foliageCount = 0;
  if (!element.cache || !drawable(view) || !(foliageScale > 0) || !std::isfinite(foliageScale)) return;
  element.coordsAt(view.angles, coords);
  out.foliageCount = element.cache->evaluateInto(coords, DrawingTransform{}, out.foliage, 0);
  const std::span<Stroke> drawing(out.foliage.data(), out.foliageCount);
  const Box b = boxOf(drawing);
  const double height = b.hi.y - b.lo.y;
  if (!b.valid() || !(height > 0)) {
    out.foliageCount = 0;
    return;
  }
  const Vec2 along = view.tip - view.base;
  const double unforeshortened = branchLength * view.scale;
  const double length = foliageScale * std::max(glm::length(along), 0.5 * unforeshortened);
  // The direction from the projection, leaning on the view's roll as the branch turns end-on.
  const double r = glm::radians(view.angles.roll);
  Vec2 dir = along + 0.25 * unforeshortened * Vec2{std::sin(r), -std::cos(r)};
  const double dirLength = glm::length(dir);
  dir = dirLength > 0 && std::isfinite(dirLength) ? dir / dirLength : Vec2{0, -1};
  const Vec2 middle = 0.5 * (view.base + view.tip);
  const Vec2 lower{0.5 * (b.lo.x + b.hi.x), b.hi.y};
  const Affine m = placeFoliage(lower, height, middle - 0.5 * length * dir, middle + 0.5 * length * dir);
  const double lines = lineScale(length / height, view.scale);
  for (Stroke& s : drawing) transform(s, m, lines);
}

void drawStick(const BranchInView& view, BranchWidths widths, Stroke& out) {
  out.id.clear();
  out.samples.clear();
  out.flow.clear();
  out.flowWeights.clear();
  out.flowRuns.clear();
  out.lean.clear();
  out.closed = false;
  out.visible = true;
  out.style = StrokeStyle{};
  out.style.color = Rgba{0.29f, 0.18f, 0.09f, 1};  // dark brown
  out.device = Device::Pen;
  std::vector<Vec2>& p = out.path.points;
  p.assign(1, view.base);
  straightSegment(p, view.tip);
  const float l = float(widths.lower), u = float(widths.upper);
  out.path.widths.assign({l, l + (u - l) / 3, l + 2 * (u - l) / 3, u});
  out.path.alphas.assign(4, 1.0f);
}

}  // namespace ink
