// DrawBranch's steps one by one (dissertation 8.4.2, Listing 8.2) and DrawFoliage's placement
// (8.4.3): alignment, flattening of foot and top, widths by age, the height scaled to the
// projected length and placed, the connection of children to their parent.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geom/cubic.hpp"
#include "core/tree/branch_placement.hpp"
#include "core/tree/branch_sides.hpp"

namespace ink {
namespace {

TEST(BranchPlacement, alignment_turns_the_drawn_branch_upright_about_its_lower_midpoint) {
  const Vec2 lower{10, 100}, upper{30, 20};  // drawn leaning right
  const Affine m = alignBranch(lower, upper);
  const Vec2 l = m(lower), u = m(upper);
  EXPECT_NEAR(l.x, 10, 1e-12);
  EXPECT_NEAR(l.y, 100, 1e-12);
  EXPECT_NEAR(u.x, 10, 1e-9) << "straight above";
  EXPECT_NEAR(u.y, 100 - std::hypot(20, 80), 1e-9);
  EXPECT_NEAR(m.a * m.d - m.b * m.c, 1, 1e-12) << "a rotation: the animator's shape is kept";
  const Affine id = alignBranch({0, 0}, {0, 0});
  EXPECT_EQ(id(Vec2{3, 4}).x, 3) << "nothing to align: unchanged";
}

TEST(BranchPlacement, the_aligned_branch_spans_the_projected_base_to_tip_keeping_its_widths) {
  // An aligned drawing 50 px tall, 10 px wide at its foot; the branch projects from (200, 300)
  // to (260, 220): 100 px long, leaning right.
  const Vec2 lowerMid{0, 0};
  const Affine m = placeAlignedBranch(lowerMid, 50, {200, 300}, {260, 220});
  const Vec2 foot = m(lowerMid), top = m({0, -50});
  EXPECT_NEAR(foot.x, 200, 1e-9);
  EXPECT_NEAR(foot.y, 300, 1e-9);
  EXPECT_NEAR(top.x, 260, 1e-9);
  EXPECT_NEAR(top.y, 220, 1e-9);
  const Vec2 left = m({-5, 0}), right = m({5, 0});
  EXPECT_NEAR(std::hypot(right.x - left.x, right.y - left.y), 10, 1e-9) << "the width is not stretched";
  // The drawing's right stays on the right of the branch's direction (no mirror).
  const double cross = (top.x - foot.x) * (right.y - foot.y) - (top.y - foot.y) * (right.x - foot.x);
  EXPECT_GT(cross, 0);
  // A branch seen end-on has no length: the drawing collapses onto its base, upright.
  const Affine flat = placeAlignedBranch(lowerMid, 50, {5, 5}, {5, 5});
  EXPECT_NEAR(flat({0, -50}).y, 5, 1e-12);
  EXPECT_NEAR(flat({4, 0}).x, 9, 1e-12);
}



double distance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// An aligned branch 100 px tall about x = 0, its sides a little wavy (control polygons).
BranchSides wavySides() {
  BranchSides s;
  s.left = {{-9, 0}, {-11, -30}, {-6, -70}, {-7, -100}};
  s.right = {{8, 0}, {10, -40}, {5, -60}, {6, -100}};
  return s;
}

TEST(BranchSides, widths_by_age_turn_each_side_rigidly_to_the_foot_and_top_widths) {
  BranchSides s = wavySides();
  const BranchSides before = s;
  setWidths(s, 0, 12, 6);  // w_l = 12 at the foot, w_(l-1) = 6 at the top
  EXPECT_NEAR(s.lowerRight().x - s.lowerLeft().x, 12, 1e-9);
  EXPECT_NEAR(s.upperRight().x - s.upperLeft().x, 6, 1e-9);
  EXPECT_NEAR(s.lowerLeft().x, -6, 1e-9) << "about the midline";
  EXPECT_LT(s.upperLeft().y, s.lowerLeft().y) << "still upright";
  // Only turned and moved: every distance within a side is kept (the animator's shape).
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) {
      EXPECT_NEAR(distance(s.left[i], s.left[j]), distance(before.left[i], before.left[j]), 1e-9);
      EXPECT_NEAR(distance(s.right[i], s.right[j]), distance(before.right[i], before.right[j]), 1e-9);
    }
  // Younger branches are narrower: the same drawing at three ages.
  double previousFoot = 1e9;
  for (int age : {3, 2, 1}) {
    BranchSides a = wavySides();
    setWidths(a, 0, 2.0 * age + 2, 2.0 * age);
    const double foot = a.lowerRight().x - a.lowerLeft().x;
    EXPECT_LT(foot, previousFoot);
    previousFoot = foot;
  }
}

TEST(BranchSides, a_side_too_short_to_lean_that_far_leans_as_far_as_it_can) {
  BranchSides s;
  s.left = {{-1, 0}, {-1, -2}};
  s.right = {{1, 0}, {1, -2}};
  setWidths(s, 0, 40, 0);  // each top would come in by 20 px over a chord of 2
  EXPECT_NEAR(s.upperLeft().x - s.lowerLeft().x, 2, 1e-9);
  EXPECT_TRUE(std::isfinite(s.upperLeft().y));
  BranchSides empty;
  setWidths(empty, 0, 4, 2);  // nothing to do, nothing broken
  EXPECT_TRUE(empty.left.empty());
}

TEST(BranchSides, one_child_joins_its_feet_to_the_parents_top) {
  BranchSides parent = wavySides(), child = wavySides();
  for (Vec2& p : child.left) p = {p.x + 3, p.y - 104};
  for (Vec2& p : child.right) p = {p.x + 3, p.y - 104};
  const Vec2 handleBefore = child.left[1], footBefore = child.left[0];
  std::vector<BranchSides*> children = {&child};
  connectToParent(parent, children);
  EXPECT_EQ(child.lowerLeft().x, parent.upperLeft().x);
  EXPECT_EQ(child.lowerLeft().y, parent.upperLeft().y);
  EXPECT_EQ(child.lowerRight().x, parent.upperRight().x);
  EXPECT_EQ(child.lowerRight().y, parent.upperRight().y);
  EXPECT_NEAR(child.left[1].x - child.left[0].x, handleBefore.x - footBefore.x, 1e-12) << "the handle came along";
  EXPECT_EQ(child.upperLeft().y, -204) << "the rest of the child stays";
}

TEST(BranchSides, of_several_children_the_outermost_on_screen_join_the_parents_outer_points) {
  BranchSides parent = wavySides();
  BranchSides a = wavySides(), b = wavySides(), c = wavySides();
  const auto shift = [](BranchSides& s, double dx) {
    for (Vec2& p : s.left) p = {p.x + dx, p.y - 100};
    for (Vec2& p : s.right) p = {p.x + dx, p.y - 100};
  };
  shift(a, 20);   // right
  shift(b, -25);  // left
  shift(c, 0);    // middle
  const BranchSides middleBefore = c;
  std::vector<BranchSides*> children = {&a, &b, &c};
  connectToParent(parent, children);
  EXPECT_EQ(b.lowerLeft().x, parent.upperLeft().x) << "the leftmost child's lower-left";
  EXPECT_EQ(a.lowerRight().x, parent.upperRight().x) << "the rightmost child's lower-right";
  EXPECT_NE(b.lowerRight().x, parent.upperRight().x);
  EXPECT_EQ(c, middleBefore) << "a child between them is left alone";
}



TEST(BranchSides, flattening_slides_each_end_along_its_own_curve_to_a_level_foot_and_top) {
  // The left foot is 6 px lower than the right, the tops 4 px apart.
  BranchSides s;
  s.left = {{-9, 3}, {-11, -30}, {-6, -70}, {-7, -102}};
  s.right = {{8, -3}, {10, -40}, {5, -60}, {6, -98}};
  const Cubic leftBefore{{s.left[0], s.left[1], s.left[2], s.left[3]}};
  const Cubic rightBefore{{s.right[0], s.right[1], s.right[2], s.right[3]}};
  flattenEnds(s);
  EXPECT_NEAR(s.lowerLeft().y, 0, 1e-9);
  EXPECT_NEAR(s.lowerRight().y, 0, 1e-9);
  EXPECT_NEAR(s.upperLeft().y, -100, 1e-9);
  EXPECT_NEAR(s.upperRight().y, -100, 1e-9);
  // The left foot moved in along its curve; the right one out, along the curve's extension:
  // both still on the animator's curves (the same polynomials).
  EXPECT_NEAR(distance(leftBefore.at(leftBefore.nearestT(s.lowerLeft())), s.lowerLeft()), 0, 1e-6);
  const Cubic rightAfter{{s.right[0], s.right[1], s.right[2], s.right[3]}};
  for (double t : {0.25, 0.5, 0.75}) {
    const Vec2 q = rightAfter.at(t);
    EXPECT_NEAR(distance(rightBefore.at(rightBefore.nearestT(q)), q), 0, 1e-6) << "the same curve, reparametrised";
  }
  // Not whole cubics: left alone.
  BranchSides odd;
  odd.left = {{0, 0}, {0, -1}};
  odd.right = {{1, 0}, {1, -1}};
  const BranchSides oddBefore = odd;
  flattenEnds(odd);
  EXPECT_EQ(odd, oddBefore);
}

TEST(BranchPlacement, foliage_is_scaled_whole_to_the_projected_length_and_placed) {
  // Foliage 40 px tall and 30 wide, on a branch projected 80 px long, straight up from (10, 10).
  const Affine m = placeFoliage({0, 0}, 40, {10, 10}, {10, -70});
  const Vec2 top = m({0, -40}), right = m({15, 0});
  EXPECT_NEAR(top.x, 10, 1e-9);
  EXPECT_NEAR(top.y, -70, 1e-9);
  EXPECT_NEAR(right.x, 10 + 30, 1e-9) << "twice as wide too: foliage keeps its proportions";
}


}  // namespace
}  // namespace ink
