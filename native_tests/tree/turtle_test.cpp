// The 3D turtle: known shapes (a Koch curve, a symmetric fork), the turns in 3D, width, f,
// $, |, tropism, the branch hierarchy (parents, order, age, frames relative to the parent),
// and strings it refuses.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/matrix.hpp>

#include "core/tree/branch_widths.hpp"
#include "core/tree/grow.hpp"
#include "core/tree/turtle.hpp"
#include "native_tests/tree/tree_fixtures.hpp"

namespace ink {
namespace {

using tree_test::rules;

TreeSkeleton grown(std::string_view text, DeriveOptions o = {}) {
  auto t = growSkeleton(text, o);
  EXPECT_TRUE(t.ok()) << t.error();
  return t.valueOr(TreeSkeleton{});
}

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(Turtle, it_starts_heading_up_the_screen_with_left_to_the_left_and_up_towards_the_camera) {
  const glm::dmat3 f = turtleStartFrame();
  expectNear(f[0], {0, -1, 0});
  expectNear(f[1], {-1, 0, 0});
  expectNear(f[2], {0, 0, -1});
  expectNear(glm::cross(f[0], f[1]), f[2]);  // H x L = U: a right-handed frame
}

TEST(Turtle, a_koch_curve_spans_three_to_the_depth_in_the_picture_plane) {
  // The triadic Koch curve, F -> F-F++F-F at 60 degrees: 4^n segments spanning 3^n.
  for (int depth = 0; depth <= 4; ++depth) {
    DeriveOptions o;
    o.depth = depth;
    const TreeSkeleton t = grown("axiom: F\nangle: 60\nstep: 1\nF -> F-F++F-F\n", o);
    ASSERT_EQ(t.branches.size(), std::size_t(std::pow(4, depth)));
    expectNear(t.branches.back().tip, {0, -std::pow(3, depth), 0}, 1e-9);
    double lowest = 0;
    for (const Branch& b : t.branches) {
      EXPECT_NEAR(b.tip.z, 0, 1e-12) << "+ and - turn in the picture plane";
      EXPECT_EQ(b.order, 0) << "one axis";
      lowest = std::max(lowest, b.tip.x);
    }
    if (depth >= 1) EXPECT_NEAR(lowest, std::sqrt(3) / 2 * std::pow(3, depth - 1), 1e-9) << "the peak's height";
    // A chain: each segment's age counts the segments after it.
    EXPECT_EQ(t.branches.front().age, int(t.branches.size()));
    EXPECT_EQ(t.branches.back().age, 1);
  }
}

TEST(Turtle, a_symmetric_fork_puts_its_branches_mirrored) {
  const TreeSkeleton t = grown("axiom: F(10) [ +(45) F(5) ] [ -(45) F(5) ]\n");
  ASSERT_EQ(t.branches.size(), 3u);
  const double s = 5 * std::sqrt(0.5);
  expectNear(t.branches[0].tip, {0, -10, 0});
  expectNear(t.branches[1].base, {0, -10, 0});
  expectNear(t.branches[1].tip, {-s, -10 - s, 0});  // + turns towards L, the screen's left
  expectNear(t.branches[2].tip, {s, -10 - s, 0});
  EXPECT_EQ(t.branches[1].parent, 0);
  EXPECT_EQ(t.branches[2].parent, 0);
  EXPECT_EQ(t.branches[0].order, 0);
  EXPECT_EQ(t.branches[1].order, 1);
  EXPECT_EQ(t.branches[2].order, 1);
  EXPECT_EQ(t.branches[0].age, 2);
  EXPECT_EQ(t.branches[1].age, 1);
  EXPECT_DOUBLE_EQ(t.branches[1].length, 5);
}

TEST(Turtle, a_ternary_tree_spreads_its_branches_evenly_around_the_axis) {
  // Three branches at 120 degrees of divergence, each pitched 30 degrees off the trunk.
  const TreeSkeleton t = grown("axiom: F(10) [&(30)F(4)] /(120) [&(30)F(4)] /(120) [&(30)F(4)]\n");
  ASSERT_EQ(t.branches.size(), 4u);
  glm::dvec3 sum{0.0};
  for (int k = 1; k <= 3; ++k) {
    const glm::dvec3 d = t.branches[k].tip - t.branches[k].base;
    EXPECT_NEAR(glm::dot(glm::normalize(d), glm::dvec3(0, -1, 0)), std::cos(glm::radians(30.0)), 1e-12);
    sum += d;
  }
  EXPECT_NEAR(sum.x, 0, 1e-9);
  EXPECT_NEAR(sum.z, 0, 1e-9);
  EXPECT_NEAR(sum.y, -3 * 4 * std::cos(glm::radians(30.0)), 1e-9);
}

TEST(Turtle, pitch_and_roll_turn_about_left_and_heading) {
  // & pitches the heading down, away from U (towards +z, into the screen).
  expectNear(grown("axiom: F &(90) F\n").branches[1].tip, {0, -1 * 10, 10});
  expectNear(grown("axiom: F ^(90) F\n").branches[1].tip, {0, -10, -10});
  // \ rolls L towards U; a pitch after a quarter roll then turns towards -x.
  expectNear(grown("axiom: F \\(90) &(90) F\n").branches[1].tip, {-10, -10, 0});
  expectNear(grown("axiom: F /(90) &(90) F\n").branches[1].tip, {10, -10, 0});
  // | turns around.
  expectNear(grown("axiom: F | F\n").branches[1].tip, {0, 0, 0});
}

TEST(Turtle, frames_stay_orthonormal_and_relative_frames_compose) {
  DeriveOptions o;
  o.seed = 3;
  o.depth = 6;
  const TreeSkeleton t = grown(
      "axiom: A\nA -> F(random(1, 3)) [ +(random(-90, 90)) &(random(0, 60)) A ] /(random(0, 360)) ^(random(0, 30)) A\n", o);
  ASSERT_GT(t.branches.size(), 60u);
  for (const Branch& b : t.branches) {
    const glm::dmat3 gram = glm::transpose(b.world) * b.world;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(gram[i][j], i == j ? 1 : 0, 1e-9);
    EXPECT_NEAR(glm::determinant(b.world), 1, 1e-9);
    expectNear(b.tip - b.base, b.length * b.world[0], 1e-9);
    if (b.parent < 0) continue;
    const Branch& p = t.branches[std::size_t(b.parent)];
    const glm::dmat3 composed = p.world * b.relative;
    for (int i = 0; i < 3; ++i) expectNear(composed[i], b.world[i], 1e-9);
    expectNear(p.tip + p.world * b.baseInParent, b.base, 1e-9);
  }
}

TEST(Turtle, f_moves_without_drawing_and_leaves_the_hierarchy_alone) {
  const TreeSkeleton t = grown("axiom: F f(5) F\n");
  ASSERT_EQ(t.branches.size(), 2u);
  EXPECT_EQ(t.branches[1].parent, 0);
  expectNear(t.branches[1].base, {0, -15, 0});
  expectNear(t.branches[1].baseInParent, {5, 0, 0});  // 5 along the parent's heading
}

TEST(Turtle, widths_come_from_bang_and_from_fs_second_parameter) {
  const TreeSkeleton t = grown("axiom: !(3) F F(1, 0.5) ! F [ !(9) F ] F\nwidth: 2\ntaper: 0.5\n");
  ASSERT_EQ(t.branches.size(), 5u);
  EXPECT_DOUBLE_EQ(t.branches[0].width, 3);
  EXPECT_DOUBLE_EQ(t.branches[1].width, 0.5);
  EXPECT_DOUBLE_EQ(t.branches[2].width, 0.25);
  EXPECT_DOUBLE_EQ(t.branches[3].width, 9);
  EXPECT_DOUBLE_EQ(t.branches[4].width, 0.25) << "] restores the width";
  EXPECT_DOUBLE_EQ(grown("axiom: F\nwidth: 2\n").branches[0].width, 2);
}

TEST(Turtle, dollar_levels_the_left_axis) {
  const TreeSkeleton t = grown("axiom: &(30) \\(50) +(20) $ F\n");
  ASSERT_EQ(t.branches.size(), 1u);
  const glm::dmat3 f = t.branches[0].world;
  EXPECT_NEAR(f[1].y, 0, 1e-12) << "L horizontal";
  EXPECT_NEAR(glm::length(f[1]), 1, 1e-12);
  expectNear(glm::cross(f[0], f[1]), f[2]);
  EXPECT_LT(f[2].y, 0) << "U keeps pointing up-ish";
}

TEST(Turtle, tropism_bends_the_heading_towards_its_direction) {
  // A branch set off horizontally bends down (+y) by e * |H x T| after each F.
  const TreeSkeleton t = grown("axiom: +(90) F F F F\ntropism: 0, 1, 0, 0.2\n");
  ASSERT_EQ(t.branches.size(), 4u);
  EXPECT_NEAR(t.branches[0].world[0].y, 0, 1e-12);
  EXPECT_NEAR(std::asin(t.branches[1].world[0].y), 0.2, 1e-12) << "the first bend: 0.2 rad";
  for (int k = 1; k < 4; ++k) EXPECT_GT(t.branches[k].world[0].y, t.branches[k - 1].world[0].y);
  // Straight up against the pull there is nothing to bend about.
  EXPECT_NEAR(grown("axiom: F F\ntropism: 0, 1, 0, 0.5\n").branches[1].world[0].y, -1, 1e-12);
}

TEST(Turtle, order_counts_axes_and_age_counts_generations_to_the_farthest_tip) {
  // A trunk of three segments, a lateral at the first node with its own lateral, a second
  // bracket right inside the first that is still one lateral.
  const TreeSkeleton t = grown("axiom: F [ +F [ -F ] F ] F [[ -F ]] F\n");
  ASSERT_EQ(t.branches.size(), 7u);
  const int orders[] = {0, 1, 2, 1, 0, 1, 0};
  const int parents[] = {-1, 0, 1, 1, 0, 4, 4};
  const int ages[] = {3, 2, 1, 1, 2, 1, 1};
  for (int k = 0; k < 7; ++k) {
    EXPECT_EQ(t.branches[k].order, orders[k]) << k;
    EXPECT_EQ(t.branches[k].parent, parents[k]) << k;
    EXPECT_EQ(t.branches[k].age, ages[k]) << k;
  }
  EXPECT_EQ(t.oldestAge(), 3);
  EXPECT_EQ(t.highestOrder(), 2);
}

TEST(Turtle, zero_and_negative_lengths_draw_nothing_but_move) {
  const TreeSkeleton t = grown("axiom: F(0) F(-2) F(1)\n");
  ASSERT_EQ(t.branches.size(), 1u);
  expectNear(t.branches[0].base, {0, 2, 0});
}

TEST(Turtle, strings_it_cannot_draw_are_refused_with_the_module) {
  const auto refused = [](std::string_view text) { return growSkeleton(text).error(); };
  EXPECT_EQ(refused("axiom: F ] F\n"), "module 2: ] closes a branch that was never opened");
  EXPECT_EQ(refused("axiom: F(0 / 0)\n"), "module 1 (F): its length is not a finite number");
  EXPECT_EQ(refused("axiom: F +(1 / 0)\n"), "module 2 (+): its angle is not a finite number");
  EXPECT_EQ(refused("axiom: !(-1) F\n"), "module 1 (!): a width is 0 or more");
  EXPECT_EQ(refused("axiom: F(1, -2)\n"), "module 1 (F): a width is 0 or more");
  // An unclosed [ is harmless: the rest of the string is that branch.
  EXPECT_EQ(growSkeleton("axiom: F [ F\n").value().branches.size(), 2u);
}

TEST(Turtle, ages_set_the_widths_from_tip_to_trunk) {
  const AgeWidths w{1, 9, 1};
  EXPECT_DOUBLE_EQ(ageWidth(0, 4, w), 1);
  EXPECT_DOUBLE_EQ(ageWidth(2, 4, w), 5);
  EXPECT_DOUBLE_EQ(ageWidth(4, 4, w), 9);
  EXPECT_DOUBLE_EQ(ageWidth(7, 4, w), 9) << "clamped";
  EXPECT_DOUBLE_EQ(ageWidth(2, 4, {1, 9, 2}), 3) << "an exponent keeps young branches thin longer";
  // Each branch starts at w_age and ends at w_(age-1): the oldest child starts as wide as its
  // parent ends.
  const TreeSkeleton t = grown("axiom: F [ +F F ] F\n");
  const int oldest = t.oldestAge();
  for (const Branch& b : t.branches) {
    if (b.parent < 0) continue;
    const Branch& p = t.branches[std::size_t(b.parent)];
    EXPECT_LE(ageWidth(b.age, oldest, w), ageWidth(p.age - 1, oldest, w));
  }
  EXPECT_DOUBLE_EQ(ageWidth(t.branches[1].age, oldest, w), ageWidth(t.branches[0].age - 1, oldest, w));
}

}  // namespace
}  // namespace ink
