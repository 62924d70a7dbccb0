// DrawBranch on a real in-between, one step at a time (dissertation 8.4.2): the anatomy read
// from the animator's branch, then alignment, flattening, widths by age, placement, the body
// redrawn; DrawFoliage's placement (8.4.3); sticks when there is no branch drawing.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "core/anim/rotation.hpp"
#include "core/tree/branch_drawing.hpp"
#include "core/tree/branch_placement.hpp"
#include "core/tree/grow.hpp"
#include "native_tests/tree/tree_models.hpp"

namespace ink {
namespace {

using tree_test::Repository;

bool allFinite(const std::vector<Stroke>& strokes, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k) {
    for (const Vec2& p : strokes[k].path.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
    for (float w : strokes[k].path.widths)
      if (!std::isfinite(w)) return false;
  }
  return true;
}

// One branch of `rules` (its first) seen by the rest camera.
BranchInView firstBranchSeen(const char* rules, TreePlacement placement = {}) {
  std::vector<BranchInView> v;
  seeBranches(growSkeleton(rules).value(), placement, Camera{}, v);
  return v.at(0);
}

TEST(BranchAnatomy, the_two_tallest_open_curves_are_the_sides_left_by_mean_x_and_the_filled_one_the_body) {
  const std::vector<Stroke> drawing = tree_test::branchDrawing(30, 10, 0);
  const BranchAnatomy a = readBranchAnatomy(drawing);
  EXPECT_TRUE(a.hasSides());
  EXPECT_EQ(a.body, "body");
  EXPECT_TRUE((a.sideA == "left" && a.sideB == "right") || (a.sideA == "right" && a.sideB == "left"));
  const AnatomyInDrawing at = findAnatomy(a, drawing);
  EXPECT_EQ(drawing[std::size_t(at.left)].id, "left");
  EXPECT_EQ(drawing[std::size_t(at.right)].id, "right");
  EXPECT_EQ(drawing[std::size_t(at.body)].id, "body");
  EXPECT_FALSE(at.leftFromTop);
  EXPECT_TRUE(at.rightFromTop) << "the right side was drawn from the top down";
  // Mirrored (seen from behind, say), the curve called "left" is on the right: read per drawing.
  std::vector<Stroke> mirrored = drawing;
  for (Stroke& s : mirrored)
    for (Vec2& p : s.path.points) p.x = -p.x;
  const AnatomyInDrawing m = findAnatomy(a, mirrored);
  EXPECT_EQ(mirrored[std::size_t(m.left)].id, "right");
  // Foliage has one open curve: no sides, placed whole.
  EXPECT_FALSE(readBranchAnatomy(tree_test::foliageDrawing(0, 0, 0)).hasSides());
  EXPECT_FALSE(readBranchAnatomy({}).hasSides());
}

TEST(DrawBranch, each_step_on_a_real_inbetween_aligns_flattens_sets_widths_and_places) {
  const Repository repo({tree_test::branchModel("b")});
  const TreeElement& e = repo.elements.branches[0];
  std::vector<double> coords;
  e.coordsAt(ViewAngles{30, 20, 0}, coords);
  std::vector<Stroke> d;
  e.cache->evaluate(coords, d);
  const AnatomyInDrawing at = findAnatomy(e.anatomy, d);
  ASSERT_TRUE(at.hasSides());
  BranchSides s;
  s.left = d[std::size_t(at.left)].path.points;
  s.right = d[std::size_t(at.right)].path.points;
  if (at.rightFromTop) std::reverse(s.right.begin(), s.right.end());
  const Vec2 lower = 0.5 * (s.lowerLeft() + s.lowerRight()), upper = 0.5 * (s.upperLeft() + s.upperRight());
  ASSERT_GT(std::abs(upper.x - lower.x), 3) << "the in-between leans: there is something to align";
  // 1. aligned: the midline is vertical.
  const Affine align = alignBranch(lower, upper);
  for (Vec2& p : s.left) p = align(p);
  for (Vec2& p : s.right) p = align(p);
  EXPECT_NEAR(0.5 * (s.upperLeft().x + s.upperRight().x), 0.5 * (s.lowerLeft().x + s.lowerRight().x), 1e-9);
  // 2. flattened: foot and top level.
  flattenEnds(s);
  EXPECT_NEAR(s.lowerLeft().y, s.lowerRight().y, 1e-9);
  EXPECT_NEAR(s.upperLeft().y, s.upperRight().y, 1e-9);
  // 3. widths by age: D_x = w_l at the foot, w_(l-1) at the top.
  const double midX = align(lower).x;
  setWidths(s, midX, 12, 7);
  EXPECT_NEAR(s.lowerRight().x - s.lowerLeft().x, 12, 1e-9);
  EXPECT_NEAR(s.upperRight().x - s.upperLeft().x, 7, 1e-9);
  // 4. placed: the midpoints on the projected base and tip.
  const Vec2 foot = 0.5 * (s.lowerLeft() + s.lowerRight()), top = 0.5 * (s.upperLeft() + s.upperRight());
  const Affine place = placeAlignedBranch(foot, foot.y - top.y, {300, 200}, {340, 120});
  EXPECT_NEAR(glm::length(place(foot) - Vec2{300, 200}), 0, 1e-9);
  EXPECT_NEAR(glm::length(place(top) - Vec2{340, 120}), 0, 1e-9);
}

TEST(DrawBranch, the_whole_step_puts_the_midpoints_on_base_and_tip_at_the_widths_by_age) {
  const Repository repo({tree_test::branchModel("b")});
  TreePlacement tilted;
  tilted.position = {40, 30, 0};
  tilted.orientation = rotationOf({0, 0, 35});  // the tree rolled: the branch leans right on screen
  const BranchInView v = firstBranchSeen("axiom: F(150)\n", tilted);
  DrawnBranch b;
  std::vector<double> coords;
  drawBranch(repo.elements.branches[0], v, {14, 9}, b, coords);
  ASSERT_TRUE(b.drawn);
  ASSERT_TRUE(b.anatomy.hasSides());
  const BranchSides& s = b.sides;
  const Vec2 dir = branchDirection(v), across{-dir.y, dir.x};
  EXPECT_NEAR(glm::length(0.5 * (s.lowerLeft() + s.lowerRight()) - v.base), 0, 1e-6) << "foot on the base";
  EXPECT_NEAR(glm::length(0.5 * (s.upperLeft() + s.upperRight()) - v.tip), 0, 1e-6) << "top on the tip";
  EXPECT_NEAR(glm::dot(s.lowerRight() - s.lowerLeft(), across), 14, 1e-6) << "w_l across the foot";
  EXPECT_NEAR(glm::dot(s.upperRight() - s.upperLeft(), across), 9, 1e-6) << "w_(l-1) across the top";
  EXPECT_GT(glm::dot(s.lowerRight() - s.lowerLeft(), across), 0) << "not mirrored";
  // The drawing, upright, comes out along its projected base to tip: a rotation of the tree in
  // the picture plane (roll) turns it with the branch.
  const Vec2 along = v.tip - v.base;
  EXPECT_GT(along.x, 50) << "rolled 35 degrees clockwise: the tip went right";
  const Vec2 fromRoll{std::sin(v.angles.roll * M_PI / 180), -std::cos(v.angles.roll * M_PI / 180)};
  EXPECT_NEAR(glm::dot(fromRoll, dir), 1, 1e-3) << "the view's roll agrees with the projected direction";
  finishBranch(b);
  ASSERT_TRUE(allFinite(b.strokes, b.strokeCount));
  // The sides' strokes took the sides (the right one in the order it was drawn, top first).
  const Stroke& left = b.strokes[std::size_t(b.anatomy.left)];
  const Stroke& right = b.strokes[std::size_t(b.anatomy.right)];
  EXPECT_EQ(left.path.points.front(), s.lowerLeft());
  EXPECT_EQ(right.path.points.front(), s.upperRight());
  EXPECT_EQ(right.path.points.back(), s.lowerRight());
  // The body redrawn from them: up the left, across, down the right, closed at the left foot.
  const Stroke& body = b.strokes[std::size_t(b.anatomy.body)];
  EXPECT_TRUE(body.closed);
  ASSERT_TRUE(body.style.fill.has_value());
  EXPECT_EQ(body.path.points.front(), s.lowerLeft());
  EXPECT_EQ(body.path.points.back(), s.lowerLeft());
  EXPECT_EQ(body.path.points[s.left.size() - 1], s.upperLeft());
  EXPECT_EQ(body.path.points[s.left.size() + 2], s.upperRight());
  EXPECT_EQ((body.path.points.size() - 1) % 3, 0u);
  EXPECT_EQ(body.path.widths.size(), body.path.points.size());
  // The bark mark followed the branch: it lies within the branch, between base and tip.
  for (std::size_t k = 0; k < b.strokeCount; ++k) {
    if (b.strokes[k].id != "bark") continue;
    for (const Vec2& p : b.strokes[k].path.points) {
      const double t = glm::dot(p - v.base, dir) / glm::length(along);
      EXPECT_GT(t, 0.2);
      EXPECT_LT(t, 0.8);
      EXPECT_LT(std::abs(glm::dot(p - v.base, across)), 14);
    }
  }
}

TEST(DrawBranch, a_branch_behind_the_camera_or_not_finite_is_not_drawn_and_one_seen_end_on_is_finite) {
  const Repository repo({tree_test::branchModel("b")});
  DrawnBranch b;
  std::vector<double> coords;
  BranchInView behind = firstBranchSeen("axiom: F(100)\n");
  behind.inFront = false;
  drawBranch(repo.elements.branches[0], behind, {10, 8}, b, coords);
  EXPECT_FALSE(b.drawn);
  BranchInView broken = firstBranchSeen("axiom: F(100)\n");
  broken.tip.x = std::nan("");
  drawBranch(repo.elements.branches[0], broken, {10, 8}, b, coords);
  EXPECT_FALSE(b.drawn);
  // Pointing straight at the camera (& turns it into the screen... and ^ towards the camera).
  const BranchInView endOn = firstBranchSeen("axiom: ^(90) F(100)\n");
  EXPECT_NEAR(glm::length(endOn.tip - endOn.base), 0, 1e-6);
  drawBranch(repo.elements.branches[0], endOn, {10, 8}, b, coords);
  ASSERT_TRUE(b.drawn);
  finishBranch(b);
  EXPECT_TRUE(allFinite(b.strokes, b.strokeCount));
  EXPECT_NEAR(glm::length(b.sides.lowerRight() - b.sides.lowerLeft()), 10, 1e-6) << "a sliver of the branch's width";
}

TEST(DrawBranch, a_drawing_without_two_sides_is_placed_whole_by_its_box) {
  DocumentModel m = makeDocumentModel("odd", "odd");
  m.treeRole = TreeRole::Branch;
  Extreme x;
  x.id = "e";
  x.coords = {0, 0};
  x.curves = {tree_test::curve("only", {{0, 0}, {5, -30}, {-5, -60}, {0, -90}}, 2)};
  m.extremes.push_back(x);
  const Repository repo({m});
  EXPECT_FALSE(repo.elements.branches[0].anatomy.hasSides());
  const BranchInView v = firstBranchSeen("axiom: F(120)\n");
  DrawnBranch b;
  std::vector<double> coords;
  drawBranch(repo.elements.branches[0], v, {6, 4}, b, coords);
  ASSERT_TRUE(b.drawn);
  ASSERT_EQ(b.strokeCount, 1u);
  const auto& p = b.strokes[0].path.points;
  EXPECT_NEAR(p.front().y, v.base.y, 1e-9);
  EXPECT_NEAR(p.back().y, v.tip.y, 1e-9);
  EXPECT_NEAR(p.front().x, v.base.x, 1e-9) << "the box's bottom centre on the base";
  double lo = 1e9, hi = -1e9;
  for (const Vec2& q : p) lo = std::min(lo, q.x), hi = std::max(hi, q.x);
  EXPECT_NEAR(hi - lo, 5, 1e-9) << "its width scaled to the branch's mean width";
}

TEST(DrawFoliage, foliage_is_scaled_to_the_branch_length_centred_on_its_middle_and_turned_with_it) {
  const Repository repo({tree_test::foliageModel("f")});
  TreePlacement tilted;
  tilted.orientation = rotationOf({0, 0, -40});
  const BranchInView v = firstBranchSeen("axiom: F(100)\n", tilted);
  DrawnBranch b;
  std::vector<double> coords;
  b.drawn = true;
  drawFoliage(repo.elements.foliage[0], v, 100, 1.5, b, coords);
  ASSERT_EQ(b.foliageCount, 2u);
  const Stroke& cloud = b.foliage[0];
  EXPECT_EQ(cloud.id, "cloud");
  // Along the branch's direction the cloud spans 1.5 branch lengths about its middle.
  const Vec2 dir = branchDirection(v), middle = 0.5 * (v.base + v.tip);
  double lo = 1e9, hi = -1e9;
  for (const Vec2& p : cloud.path.points) {
    const double t = glm::dot(p - middle, dir);
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  EXPECT_NEAR(hi - lo, 150, 1e-6);
  EXPECT_NEAR(hi + lo, 0, 1e-6);
  EXPECT_GT(cloud.path.widths[0], 0);
  EXPECT_TRUE(allFinite(b.foliage, b.foliageCount));
}

TEST(Sticks, a_stick_runs_from_base_to_tip_at_the_widths_by_age_in_dark_brown) {
  const BranchInView v = firstBranchSeen("axiom: +(20) F(100)\n");
  Stroke s;
  drawStick(v, {8, 5}, s);
  ASSERT_EQ(s.path.points.size(), 4u);
  EXPECT_EQ(s.path.points.front(), v.base);
  EXPECT_EQ(s.path.points.back(), v.tip);
  EXPECT_EQ(s.path.widths.front(), 8.0f);
  EXPECT_EQ(s.path.widths.back(), 5.0f);
  EXPECT_FALSE(s.closed);
  EXPECT_FALSE(s.style.fill.has_value());
  EXPECT_GT(s.style.color.r, s.style.color.b) << "brown";
}

}  // namespace
}  // namespace ink
