// Drawing a tree, the parts built so far (dissertation 8.4): the seeded assignment of the
// animator's drawings (Listing 8.1), how the camera sees each branch, and the back-to-front
// order with hysteresis in a camera orbit. DrawBranch's steps: branch_drawing_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/trigonometric.hpp>
#include <numeric>
#include <set>

#include "core/anim/rotation.hpp"
#include "core/tree/grow.hpp"
#include "core/tree/lsystem_reader.hpp"
#include "core/tree/tree_assignment.hpp"
#include "core/tree/tree_draw_order.hpp"
#include "core/tree/tree_presets.hpp"
#include "core/tree/tree_view.hpp"

namespace ink {
namespace {

TreeSkeleton preset(const char* id) { return growSkeleton(treePreset(id)->rules).value(); }

// A camera orbiting the tree's middle at `degrees` about the vertical, 1500 px away.
Camera orbit(double degrees, double centreY = -300) {
  Camera c;
  c.orientation.yaw = degrees;
  const glm::dmat3 r = rotationOf(c.orientation);
  c.position = glm::dvec3(0, centreY, 0) - 1500.0 * r[2];
  return c;
}

TEST(TreeAssignment, the_same_seed_gives_every_branch_the_same_drawings) {
  const TreeSkeleton t = preset("oak");
  const auto a = assignElements(t, 3, 4, {7, 2}).value();
  EXPECT_EQ(assignElements(t, 3, 4, {7, 2}).value(), a);
  EXPECT_NE(assignElements(t, 3, 4, {8, 2}).value(), a);
  ASSERT_EQ(a.branchElement.size(), t.branches.size());
  std::vector<int> used(3, 0);
  for (std::size_t i = 0; i < t.branches.size(); ++i) {
    ASSERT_LT(a.branchElement[i], 3u);
    ++used[a.branchElement[i]];
    if (t.branches[i].order >= 2) {
      EXPECT_GE(a.foliageElement[i], 0);
      EXPECT_LT(a.foliageElement[i], 4);
    } else {
      EXPECT_EQ(a.foliageElement[i], kNoFoliage) << "below the foliage order";
    }
  }
  for (int n : used) EXPECT_NEAR(n / double(t.branches.size()), 1.0 / 3, 0.06) << "every drawing is used about as often";
}

TEST(TreeAssignment, a_tree_that_grows_keeps_the_drawings_of_the_branches_it_had) {
  // One step deeper: the branches drawn first are the same ones, so they keep their drawings.
  const LSystem rules = readLSystem("axiom: A\nA -> F [ +A ] [ -A ]\n").system.value();
  DeriveOptions o;
  o.depth = 4;
  const TreeSkeleton small = growSkeleton(rules, o).value();
  const auto a = assignElements(small, 5, 5, {1, 0}).value();
  o.depth = 5;
  const TreeSkeleton big = growSkeleton(rules, o).value();
  const auto b = assignElements(big, 5, 5, {1, 0}).value();
  ASSERT_GT(big.branches.size(), small.branches.size());
  int same = 0;
  for (std::size_t i = 0; i < small.branches.size(); ++i) same += a.branchElement[i] == b.branchElement[i];
  EXPECT_EQ(same, int(small.branches.size())) << "picks go by seed and index alone";
}

TEST(TreeAssignment, more_foliage_drawings_leave_the_branch_drawings_alone_and_none_leaves_it_bare) {
  const TreeSkeleton t = preset("pine");
  const auto a = assignElements(t, 2, 1, {3, 1}).value();
  const auto b = assignElements(t, 2, 6, {3, 1}).value();
  EXPECT_EQ(a.branchElement, b.branchElement);
  const auto bare = assignElements(t, 2, 0, {3, 1}).value();
  for (std::int32_t f : bare.foliageElement) EXPECT_EQ(f, kNoFoliage);
  EXPECT_EQ(assignElements(t, 0, 3, {}).error(), "the repository has no branch to draw the tree with: draw one first");
}

TEST(TreeView, an_upright_branch_seen_from_the_front_is_at_rest_and_projected) {
  const TreeSkeleton t = growSkeleton("axiom: F(100)\n").value();
  std::vector<BranchInView> v;
  seeBranches(t, {}, Camera{}, v);  // the rest camera 1000 px in front of the z = 0 plane
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].base.x, 0, 1e-9);
  EXPECT_NEAR(v[0].base.y, 0, 1e-9);
  EXPECT_NEAR(v[0].tip.y, -100, 1e-9);
  EXPECT_NEAR(v[0].depth, 1000, 1e-9);
  EXPECT_NEAR(v[0].scale, 1, 1e-12);
  EXPECT_NEAR(v[0].angles.yaw, 0, 1e-9);
  // The line of sight goes to the branch's middle, 50 px above the camera's axis: seen a little
  // from below, as a model there would be.
  EXPECT_NEAR(v[0].angles.pitch, -glm::degrees(std::atan(50.0 / 1000)), 1e-9);
  EXPECT_TRUE(v[0].inFront);
  // The drawing frame of a branch straight up at rest is the identity.
  const glm::dmat3 f = branchDrawingFrame(t.branches[0]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(f[i][j], i == j ? 1 : 0, 1e-12);
}

TEST(TreeView, a_branch_turned_away_is_seen_from_its_side_and_the_camera_orbit_turns_the_yaw) {
  // A branch leaning into the screen: & pitches H towards +z; the camera sees its drawing from below.
  const TreeSkeleton t = growSkeleton("axiom: &(90) F(100)\n").value();
  std::vector<BranchInView> v;
  seeBranches(t, {}, Camera{}, v);
  EXPECT_NEAR(std::abs(v[0].angles.pitch), 90, 1e-6) << "looking along the branch";
  // An upright branch, the camera orbiting level with its middle: the yaw follows the orbit as
  // a model's does (a camera turned by a sees the drawing at yaw -a), the pitch stays 0.
  const TreeSkeleton up = growSkeleton("axiom: F(100)\n").value();
  for (double a : {30.0, 90.0, 200.0}) {
    Camera c = orbit(a, -50);
    seeBranches(up, {}, c, v);
    EXPECT_NEAR(v[0].angles.yaw, wrapDegrees360(-a), 1e-6) << a;
    EXPECT_NEAR(v[0].angles.pitch, 0, 1e-6) << a;
  }
}

TEST(TreeView, the_placement_moves_turns_and_scales_the_tree) {
  const TreeSkeleton t = growSkeleton("axiom: F(100)\n").value();
  TreePlacement p;
  p.position = {50, 20, 0};
  p.scale = 2;
  std::vector<BranchInView> v;
  seeBranches(t, p, Camera{}, v);
  EXPECT_NEAR(v[0].base.x, 50, 1e-9);
  EXPECT_NEAR(v[0].tip.y, 20 - 200, 1e-9);
  EXPECT_NEAR(v[0].scale, 2, 1e-12) << "picture px per tree px";
}

TEST(TreeView, the_branches_view_angles_are_viewAnglesOfs_bit_for_bit) {
  // seeBranches computes the camera's rotation once a frame; the angles must not change by it.
  const TreeSkeleton t = preset("oak");
  std::vector<BranchInView> v;
  for (double yaw : {0.0, 33.0, 90.0, 181.5, 300.0})
    for (double pitch : {-60.0, 0.0, 25.0}) {
      Camera c = orbit(yaw);
      c.orientation.pitch = pitch;
      c.orientation.roll = yaw / 10;
      seeBranches(t, {}, c, v);
      for (std::size_t i = 0; i < t.branches.size(); ++i) {
        const Branch& b = t.branches[i];
        const ViewAngles a = viewAnglesOf(branchDrawingFrame(b), 0.5 * (b.base + b.tip), c);
        ASSERT_EQ(v[i].angles.yaw, a.yaw) << i;
        ASSERT_EQ(v[i].angles.pitch, a.pitch) << i;
        ASSERT_EQ(v[i].angles.roll, a.roll) << i;
      }
    }
}

TEST(TreeDrawOrder, in_a_camera_orbit_nothing_jumps_and_the_order_changes_only_where_depths_cross) {
  const TreeSkeleton t = preset("deciduous");
  std::vector<BranchInView> before, now;
  std::vector<std::size_t> previous, order;
  seeBranches(t, {}, orbit(0), before);
  orderBranches(before, {}, 2.0, previous);
  std::vector<double> steps(t.branches.size() * 360, 0.0), baseSteps(t.branches.size() * 360, 0.0);
  int swapsSeen = 0;
  for (int degree = 1; degree <= 360; ++degree) {
    seeBranches(t, {}, orbit(degree), now);
    orderBranches(now, previous, 2.0, order);
    for (std::size_t i = 0; i < now.size(); ++i) {
      const double step = std::hypot(now[i].tip.x - before[i].tip.x, now[i].tip.y - before[i].tip.y);
      steps[i * 360 + std::size_t(degree - 1)] = step;
      baseSteps[i * 360 + std::size_t(degree - 1)] =
          std::hypot(now[i].base.x - before[i].base.x, now[i].base.y - before[i].base.y);
    }
    // Any pair whose order flipped since last frame really crossed: the one now in front is
    // nearer than the one now behind.
    std::vector<std::size_t> rank(order.size()), lastRank(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = k, lastRank[previous[k]] = k;
    for (std::size_t k = 0; k + 1 < order.size(); ++k) {
      const std::size_t back = order[k], front = order[k + 1];
      if (lastRank[back] > lastRank[front]) {
        ++swapsSeen;
        EXPECT_GT(now[back].depth, now[front].depth) << "degree " << degree;
      }
    }
    before = now;
    previous = order;
  }
  EXPECT_GT(swapsSeen, 0) << "an orbit does reorder branches";
  // No popping: no endpoint steps more than 3x its own mean step over the orbit.
  for (const std::vector<double>* ends : {&steps, &baseSteps})
    for (std::size_t i = 0; i < t.branches.size(); ++i) {
      const double* s = &(*ends)[i * 360];
      const double mean = std::accumulate(s, s + 360, 0.0) / 360;
      const double worst = *std::max_element(s, s + 360);
      ASSERT_LE(worst, 3 * mean + 1e-9) << "branch " << i << (ends == &steps ? " tip" : " base");
    }
}

TEST(TreeDrawOrder, small_wobbles_around_equal_depths_never_flip_the_order) {
  std::vector<BranchInView> v(2);
  v[0].inFront = v[1].inFront = true;
  std::vector<std::size_t> order = {0, 1};
  for (int k = 0; k < 50; ++k) {
    v[0].depth = 100 + (k % 2 ? 0.9 : -0.9);
    v[1].depth = 100;
    const auto previous = order;
    orderBranches(v, previous, 2.0, order);
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1}));
  }
  v[1].depth = 110;  // now clearly behind
  orderBranches(v, std::vector<std::size_t>(order), 2.0, order);
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 0}));
  v[0].inFront = false;  // behind the camera: first, and not drawn
  orderBranches(v, {}, 2.0, order);
  EXPECT_EQ(order.front(), 0u);
}

}  // namespace
}  // namespace ink
