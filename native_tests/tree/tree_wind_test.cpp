// Wind: a pure function of time that sways outer branches more than the trunk, smoothly from
// frame to frame, and nothing at all at strength 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

#include "core/tree/grow.hpp"
#include "core/tree/tree_look.hpp"
#include "core/tree/tree_presets.hpp"
#include "core/tree/tree_wind.hpp"

namespace ink {
namespace {

TreeSkeleton windTree() { return growSkeleton(treePreset("deciduous")->rules).value(); }

TEST(TreeWind, strength_zero_is_no_wind_exactly_and_the_same_time_gives_the_same_tree) {
  const TreeSkeleton rest = windTree();
  TreeSkeleton out;
  swayTree(rest, {0, 30, 2}, 7, 3.5, glm::dmat3(1.0), out);
  EXPECT_EQ(out, rest);
  swayTree(rest, {std::nan(""), 30, 2}, 7, 3.5, glm::dmat3(1.0), out);
  EXPECT_EQ(out, rest) << "a strength that is not a number is none";
  TreeSkeleton again;
  swayTree(rest, {20, 30, 0.8}, 7, 3.5, glm::dmat3(1.0), out);
  swayTree(rest, {20, 30, 0.8}, 7, 3.5, glm::dmat3(1.0), again);
  EXPECT_EQ(out, again);
  EXPECT_NE(out, rest);
  // The trunk's foot stays where it is planted.
  EXPECT_EQ(out.branches[0].base, rest.branches[0].base);
}

TEST(TreeWind, over_five_seconds_at_24_fps_no_tip_jumps_more_than_3x_its_mean_step) {
  const TreeSkeleton rest = windTree();
  const std::size_t n = rest.branches.size();
  const TreeWind wind{25, 60, 0.9};
  TreeSkeleton before, now;
  swayTree(rest, wind, 3, 0, glm::dmat3(1.0), before);
  const int frames = 5 * 24;
  std::vector<double> steps(n * std::size_t(frames));
  for (int f = 1; f <= frames; ++f) {
    swayTree(rest, wind, 3, f / 24.0, glm::dmat3(1.0), now);
    for (std::size_t i = 0; i < n; ++i)
      steps[i * std::size_t(frames) + std::size_t(f - 1)] = glm::length(now.branches[i].tip - before.branches[i].tip);
    std::swap(before, now);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double* s = &steps[i * std::size_t(frames)];
    const double mean = std::accumulate(s, s + frames, 0.0) / frames;
    ASSERT_GT(mean, 0) << "branch " << i << " moves";
    ASSERT_LE(*std::max_element(s, s + frames), 3 * mean) << "branch " << i;
  }
}

TEST(TreeWind, outer_branches_sway_more_than_the_trunk_and_lean_downwind) {
  const TreeSkeleton rest = windTree();
  // The trunk's first branch and the branch whose tip is farthest from the root along the tree.
  std::size_t outer = 0;
  for (std::size_t i = 0; i < rest.branches.size(); ++i)
    if (rest.branches[i].age == 1 && rest.branches[i].tip.y < rest.branches[outer].tip.y) outer = i;
  const auto turn = [](const Branch& a, const Branch& b) {
    return std::acos(std::clamp(glm::dot(a.world[0], b.world[0]), -1.0, 1.0)) * 180 / M_PI;
  };
  double trunkMost = 0, outerMost = 0, lean = 0;
  TreeSkeleton out;
  for (int f = 0; f < 48; ++f) {
    swayTree(rest, {20, 0, 0.5}, 9, f / 24.0, glm::dmat3(1.0), out);
    trunkMost = std::max(trunkMost, turn(out.branches[0], rest.branches[0]));
    outerMost = std::max(outerMost, turn(out.branches[outer], rest.branches[outer]));
    lean += out.branches[outer].tip.x - rest.branches[outer].tip.x;
  }
  EXPECT_GT(outerMost, 4 * trunkMost);
  EXPECT_LE(outerMost, 20 * 1.0001) << "the outermost tips sway by about the strength, no more";
  EXPECT_GT(lean, 0) << "the wind blows towards +x";
}

TEST(TreeWind, the_gust_signal_is_smooth_and_between_a_fifth_and_one) {
  const TreeWind wind{10, 0, 1.5};
  double previous = gustSignal(wind, 4, 17, 0);
  for (int k = 1; k < 2000; ++k) {
    const double g = gustSignal(wind, 4, 17, k / 240.0);
    EXPECT_GE(g, 0.2 - 1e-12);
    EXPECT_LE(g, 1 + 1e-12);
    EXPECT_LT(std::abs(g - previous), 0.06) << "at most a few hundredths in a 240th of a second";
    previous = g;
  }
  EXPECT_EQ(gustSignal({10, 0, 0}, 4, 17, 1), gustSignal({10, 0, 0}, 4, 17, 9)) << "no gusts: still";
}

TEST(TreeLook, instance_values_key_the_detail_and_the_wind_over_the_rest_values) {
  TreeSpec spec;
  spec.detail = FoliageDetail::BranchOutlines;
  spec.wind = {5, 10, 0.3};
  EXPECT_EQ(treeLookOf(spec, {}), (TreeLook{FoliageDetail::BranchOutlines, {5, 10, 0.3}}));
  const TreeLook l = treeLookOf(spec, {{"tree:detail", 0.4}, {"tree:wind.strength", 12}, {"tree:wind.gusts", -3},
                                       {"tree:wind.direction", std::nan("")}, {"channel:x", 2}});
  EXPECT_EQ(l.detail, FoliageDetail::GlobalOutline) << "stepped: 0.4 is 0";
  EXPECT_EQ(l.wind.strength, 12);
  EXPECT_EQ(l.wind.gusts, 0) << "no negative gusts";
  EXPECT_EQ(l.wind.direction, 10) << "NaN ignored: the rest value stays";
  EXPECT_EQ(treeLookOf(spec, {{"tree:detail", 7}}).detail, FoliageDetail::EveryElement) << "clamped";
  EXPECT_EQ(treeLookOf(spec, {{"tree:detail", 1.6}}).detail, FoliageDetail::EveryElement);
}

}  // namespace
}  // namespace ink
