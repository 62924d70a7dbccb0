#include "core/tree/branch_sides.hpp"

#include <algorithm>
#include <cmath>

#include "core/geom/cubic.hpp"

namespace ink {

namespace {

// Turns and moves a side rigidly so its first point lands at x = footX (keeping its y) and its
// last point lies `lean` to the right of its first (negative: to the left), above it.
void lean(std::vector<Vec2>& side, double footX, double lean) {
  if (side.size() < 2) return;
  const Vec2 foot = side.front();
  const double vx = side.back().x - foot.x, vy = side.back().y - foot.y;
  const double chord = std::sqrt(vx * vx + vy * vy);
  if (!(chord > 0) || !std::isfinite(chord)) return;
  const double want = std::clamp(lean / chord, -1.0, 1.0);
  // The chord's new direction: x component `want`, pointing up the screen (y < 0); the turn
  // from the chord's direction to it, as its cosine and sine.
  const double ux = want, uy = -std::sqrt(1 - want * want);
  const double dx = vx / chord, dy = vy / chord;
  const double c = dx * ux + dy * uy, s = dx * uy - dy * ux;
  for (Vec2& p : side) {
    const double x = p.x - foot.x, y = p.y - foot.y;
    p = {footX + c * x - s * y, foot.y + s * x + c * y};
  }
}

// Moves point 0 of a side the fraction `w` of the way to `to` (all of it: exactly there), its
// handle (point 1) by the same offset.
void moveFoot(std::vector<Vec2>& side, Vec2 to, double w) {
  if (side.empty() || !(w > 0)) return;
  const Vec2 d = w >= 1 ? to - side[0] : w * (to - side[0]);
  side[0] = w >= 1 ? to : side[0] + d;
  if (side.size() > 1) side[1] = {side[1].x + d.x, side[1].y + d.y};
}

// The parameter nearest `from` in [lo, hi] where the cubic's y is `y` (the cubic extended
// past [0, 1] as the same polynomial); `from` itself when it never gets there. Newton's method
// from `from` first (a side is steep near its ends: a few steps), a scan of the interval
// where that does not settle inside it.
double tAtHeight(const Cubic& c, double y, double from, double lo, double hi) {
  // y(t) - y as a polynomial: ((k3 t + k2) t + k1) t + k0.
  const double p0 = c.p[0].y, p1 = c.p[1].y, p2 = c.p[2].y, p3 = c.p[3].y;
  const double k3 = -p0 + 3 * p1 - 3 * p2 + p3, k2 = 3 * p0 - 6 * p1 + 3 * p2, k1 = 3 * (p1 - p0), k0 = p0 - y;
  const auto f = [&](double t) { return ((k3 * t + k2) * t + k1) * t + k0; };
  const auto df = [&](double t) { return (3 * k3 * t + 2 * k2) * t + k1; };
  const double scale = std::abs(k3) + std::abs(k2) + std::abs(k1) + std::abs(k0) + 1e-300;
  double t = from;
  for (int i = 0; i < 12; ++i) {
    const double d = df(t);
    if (!(std::abs(d) > 1e-12 * scale)) break;
    const double next = t - f(t) / d;
    if (!(next >= lo && next <= hi)) break;
    if (std::abs(next - t) < 1e-13) return next;
    t = next;
  }
  if (std::abs(f(t)) <= 1e-12 * scale && t >= lo && t <= hi) return t;
  constexpr int kSteps = 64;
  double best = from, bestGap = 1e300;
  const double step = (hi - lo) / kSteps;
  for (int k = 0; k < kSteps; ++k) {
    double a = lo + k * step, b = a + step;
    double fa = f(a), fb = f(b);
    if (fa == 0) b = a, fb = 0;
    if ((fa > 0) == (fb > 0) && fb != 0) continue;
    for (int i = 0; i < 60 && b - a > 1e-14; ++i) {  // bisection: robust where the curve turns
      const double m = 0.5 * (a + b);
      if ((f(m) > 0) == (fa > 0)) a = m, fa = f(m);
      else b = m;
    }
    const double r = 0.5 * (a + b);
    if (std::abs(r - from) < bestGap) best = r, bestGap = std::abs(r - from);
  }
  return best;
}

bool wholeCubics(const std::vector<Vec2>& side) { return side.size() >= 4 && (side.size() - 1) % 3 == 0; }

Cubic segment(const std::vector<Vec2>& side, std::size_t first) {
  return Cubic{{side[first], side[first + 1], side[first + 2], side[first + 3]}};
}

void put(std::vector<Vec2>& side, std::size_t first, const Cubic& c) {
  for (int k = 0; k < 4; ++k) side[first + std::size_t(k)] = c.p[std::size_t(k)];
}

void slideFoot(std::vector<Vec2>& side, double y) {
  const Cubic c = segment(side, 0);
  put(side, 0, c.split(tAtHeight(c, y, 0, -1, 1)).second);
}

void slideTop(std::vector<Vec2>& side, double y) {
  const std::size_t last = side.size() - 4;
  const Cubic c = segment(side, last);
  put(side, last, c.split(tAtHeight(c, y, 1, 0, 2)).first);
}

}  // namespace

void flattenEnds(BranchSides& sides) {
  if (!wholeCubics(sides.left) || !wholeCubics(sides.right)) return;
  const double foot = 0.5 * (sides.lowerLeft().y + sides.lowerRight().y);
  const double top = 0.5 * (sides.upperLeft().y + sides.upperRight().y);
  if (!std::isfinite(foot) || !std::isfinite(top)) return;
  slideFoot(sides.left, foot);
  slideFoot(sides.right, foot);
  slideTop(sides.left, top);
  slideTop(sides.right, top);
}

void setWidths(BranchSides& sides, double midX, double lowerWidth, double upperWidth) {
  const double narrowing = 0.5 * (lowerWidth - upperWidth);  // how far each top comes in
  lean(sides.left, midX - 0.5 * lowerWidth, narrowing);
  lean(sides.right, midX + 0.5 * lowerWidth, -narrowing);
}

void connectToParent(const BranchSides& parent, std::vector<BranchSides*>& children, double firmness) {
  std::erase(children, nullptr);
  std::erase_if(children, [](const BranchSides* c) { return c->left.empty() || c->right.empty(); });
  if (children.empty() || parent.left.empty() || parent.right.empty()) return;
  // Children grow from the parent's tip, so their feet share one place: which is outermost is
  // read from where each one goes, its top's midpoint across the parent's top (its right).
  const Vec2 across = parent.upperRight() - parent.upperLeft();
  const double topWidth = glm::length(across);
  const Vec2 right = topWidth > 0 && std::isfinite(topWidth) ? across / topWidth : Vec2{1, 0};
  const Vec2 parentTop = 0.5 * (parent.upperLeft() + parent.upperRight());
  // A child seen end-on has its top on its foot and spins about it; its foot line does not
  // (core/tree/branch_drawing.hpp): its top is taken that far up along the foot line's normal.
  const auto key = [&](const BranchSides* c) {
    const Vec2 foot = 0.5 * (c->lowerLeft() + c->lowerRight());
    const Vec2 top = 0.5 * (c->upperLeft() + c->upperRight());
    const Vec2 line = c->lowerRight() - c->lowerLeft();
    const double width = glm::length(line);
    const Vec2 up = width > 0 && std::isfinite(width) ? Vec2{line.y, -line.x} / width : Vec2{0, 0};
    const Vec2 along = width > 0 ? foot + glm::length(top - foot) * up : top;
    return glm::dot(along - parentTop, right);
  };
  double leftmost = 1e300, rightmost = -1e300;
  for (const BranchSides* c : children) leftmost = std::min(leftmost, key(c)), rightmost = std::max(rightmost, key(c));
  // Children nearly as far out share the joint, so the joint passes from one to the other
  // smoothly as they cross (a camera orbiting the tree), instead of jumping: within half the
  // parent's top width and an eighth of the children's mean height.
  double height = 0;
  for (const BranchSides* c : children) {
    const Vec2 d = 0.5 * (c->upperLeft() + c->upperRight() - c->lowerLeft() - c->lowerRight());
    height += glm::length(d) / double(children.size());
  }
  const double margin = 0.5 * topWidth + height / 8;
  const auto weight = [&](double gap) {
    if (!(gap > 0)) return 1.0;
    if (!(margin > 0) || gap >= margin) return 0.0;
    const double t = 1 - gap / margin;
    return t * t * (3 - 2 * t);
  };
  for (BranchSides* c : children) {
    const double k = key(c);
    moveFoot(c->left, parent.upperLeft(), firmness * weight(k - leftmost));
    moveFoot(c->right, parent.upperRight(), firmness * weight(rightmost - k));
  }
}

}  // namespace ink
