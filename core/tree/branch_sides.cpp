#include "core/tree/branch_sides.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {

// Turns and moves a side rigidly so its first point lands at x = footX (keeping its y) and its
// last point lies `lean` to the right of its first (negative: to the left), above it.
void lean(std::vector<Vec2>& side, double footX, double lean) {
  if (side.size() < 2) return;
  const Vec2 foot = side.front();
  const double vx = side.back().x - foot.x, vy = side.back().y - foot.y;
  const double chord = std::hypot(vx, vy);
  if (!(chord > 0) || !std::isfinite(chord)) return;
  const double want = std::clamp(lean / chord, -1.0, 1.0);
  // The chord's new angle: x component `want`, pointing up the screen (y < 0).
  const double target = -std::acos(want);
  const double turn = target - std::atan2(vy, vx);
  const double c = std::cos(turn), s = std::sin(turn);
  for (Vec2& p : side) {
    const double x = p.x - foot.x, y = p.y - foot.y;
    p = {footX + c * x - s * y, foot.y + s * x + c * y};
  }
}

// Moves point 0 of a side to `to`, its handle (point 1) by the same offset.
void moveFoot(std::vector<Vec2>& side, Vec2 to) {
  if (side.empty()) return;
  const Vec2 d{to.x - side[0].x, to.y - side[0].y};
  side[0] = to;
  if (side.size() > 1) side[1] = {side[1].x + d.x, side[1].y + d.y};
}

}  // namespace

void setWidths(BranchSides& sides, double midX, double lowerWidth, double upperWidth) {
  const double narrowing = 0.5 * (lowerWidth - upperWidth);  // how far each top comes in
  lean(sides.left, midX - 0.5 * lowerWidth, narrowing);
  lean(sides.right, midX + 0.5 * lowerWidth, -narrowing);
}

void connectToParent(const BranchSides& parent, std::vector<BranchSides*>& children) {
  std::erase(children, nullptr);
  std::erase_if(children, [](const BranchSides* c) { return c->left.empty() || c->right.empty(); });
  if (children.empty() || parent.left.empty() || parent.right.empty()) return;
  const auto footMid = [](const BranchSides* c) { return 0.5 * (c->lowerLeft().x + c->lowerRight().x); };
  const auto [leftmost, rightmost] = std::minmax_element(
      children.begin(), children.end(), [&](const BranchSides* a, const BranchSides* b) { return footMid(a) < footMid(b); });
  moveFoot((*leftmost)->left, parent.upperLeft());
  moveFoot((*rightmost)->right, parent.upperRight());
}

}  // namespace ink
