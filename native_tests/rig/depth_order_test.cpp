// Drawing order by depth: deepest first, held steady by hysteresis so parts at nearly equal
// depth do not flicker, and the animator's "in front of" applied on top.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/rig/depth_order.hpp"

namespace ink {
namespace {

using Order = std::vector<std::size_t>;

TEST(DepthOrder, without_a_previous_order_the_deepest_comes_first_ties_by_index) {
  Order order;
  orderByDepth({5, 20, 5, -3, 20}, {}, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{1, 4, 0, 2, 3}));
}

TEST(DepthOrder, a_previous_order_of_another_size_or_not_a_permutation_is_ignored) {
  Order order;
  orderByDepth({1, 2, 3}, {0, 1}, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{2, 1, 0}));
  orderByDepth({1, 2, 3}, {0, 0, 1}, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{2, 1, 0}));
  orderByDepth({1, 2, 3}, {0, 1, 7}, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{2, 1, 0}));
}

TEST(DepthOrder, depths_crossing_slowly_swap_only_once_past_the_hysteresis) {
  // Part 0 at depth 10; part 1 starts 10 px in front of it and goes deeper by 0.25 px a frame.
  Order order = {0, 1};
  for (int frame = 0; frame <= 100; ++frame) {
    const double moving = frame * 0.25;
    const Order previous = order;
    orderByDepth({10, moving}, previous, kDepthHysteresis, order);
    if (moving - 10 > kDepthHysteresis)
      EXPECT_EQ(order, (Order{1, 0})) << "frame " << frame << ": well behind, part 1 is drawn first";
    else
      EXPECT_EQ(order, (Order{0, 1})) << "frame " << frame << ": not yet past the hysteresis";
  }
  // And back: it stays behind until it is in front by more than the hysteresis.
  for (int frame = 0; frame <= 100; ++frame) {
    const double moving = 25 - frame * 0.25;
    const Order previous = order;
    orderByDepth({10, moving}, previous, kDepthHysteresis, order);
    EXPECT_EQ(order, 10 - moving > kDepthHysteresis ? (Order{0, 1}) : (Order{1, 0})) << "frame " << frame;
  }
}

TEST(DepthOrder, noise_of_a_pixel_around_equal_depths_never_flips_the_order) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> noise(-1, 1);
  for (const Order start : {Order{0, 1, 2}, Order{2, 0, 1}}) {
    Order order = start;
    for (int frame = 0; frame < 1000; ++frame) {
      const Order previous = order;
      orderByDepth({40 + noise(rng), 40 + noise(rng), 40 + noise(rng)}, previous, kDepthHysteresis, order);
      ASSERT_EQ(order, start) << "frame " << frame;
    }
  }
}

TEST(DepthOrder, a_large_change_reorders_everything_in_one_frame) {
  Order order;
  orderByDepth({0, 10, 20, 30}, {0, 1, 2, 3}, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{3, 2, 1, 0}));
}

TEST(DepthOrder, the_previous_order_may_be_the_output_itself) {
  Order order = {0, 1, 2};
  orderByDepth({0, 50, 1}, order, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{1, 0, 2})) << "part 1 moves back past 0; 0 and 2 stay within the hysteresis";
}

TEST(DepthOrder, a_depth_that_is_not_a_number_is_drawn_in_front) {
  Order order;
  orderByDepth({NAN, 3, 1}, {}, kDepthHysteresis, order);
  EXPECT_EQ(order, (Order{1, 2, 0}));
}

// The passes after the first look only at pairs whose places changed: the order must be the
// one full bubble passes give, for many items, big and small moves, ties, infinities and NaN.
TEST(DepthOrder, looking_only_at_changed_pairs_gives_what_full_passes_give) {
  const auto fullPasses = [](const std::vector<double>& depths, Order order, double h) {
    const auto key = [](double d) { return std::isnan(d) ? -INFINITY : d; };
    for (bool swapped = true; swapped;) {
      swapped = false;
      for (std::size_t j = 0; j + 1 < order.size(); ++j)
        if (key(depths[order[j + 1]]) - key(depths[order[j]]) > h) std::swap(order[j], order[j + 1]), swapped = true;
    }
    return order;
  };
  std::mt19937 rng(5);
  for (int round = 0; round < 300; ++round) {
    const std::size_t n = 1 + rng() % 300;
    std::vector<double> depths(n);
    for (double& d : depths) {
      const unsigned pick = rng() % 20;
      d = pick == 0 ? INFINITY : pick == 1 ? NAN : pick == 2 ? -INFINITY : double(rng() % (round % 3 == 0 ? 8 : 1000));
    }
    Order previous(n);
    std::iota(previous.begin(), previous.end(), std::size_t{0});
    std::shuffle(previous.begin(), previous.end(), rng);
    const double h = round % 4 == 0 ? 0.0 : double(rng() % 30);
    Order order;
    orderByDepth(depths, previous, h, order);
    ASSERT_EQ(order, fullPasses(depths, previous, h)) << "round " << round;
  }
}

TEST(PutInFront, moves_front_to_just_after_back_when_it_was_drawn_before_it) {
  Order order = {4, 0, 3, 1, 2};
  putInFront(order, 0, 1);
  EXPECT_EQ(order, (Order{4, 3, 1, 0, 2}));
}

TEST(PutInFront, leaves_the_order_when_front_is_already_in_front_or_an_item_is_missing) {
  Order order = {4, 0, 3, 1, 2};
  putInFront(order, 2, 4);
  EXPECT_EQ(order, (Order{4, 0, 3, 1, 2}));
  putInFront(order, 9, 4);
  putInFront(order, 4, 9);
  putInFront(order, 3, 3);
  EXPECT_EQ(order, (Order{4, 0, 3, 1, 2}));
}

}  // namespace
}  // namespace ink
