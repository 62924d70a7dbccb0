// The O(n) partial depth sort (dissertation 9.3.3): buckets of a user-definable depth range,
// deepest first, particles of one bucket in their given order; its work counted to show it
// stays linear whatever the depths.
#include <gtest/gtest.h>

#include <cmath>

#include "core/gas/depth_buckets.hpp"
#include "core/gas/gas_random.hpp"

namespace ink {
namespace {

void expectBackToFront(const std::vector<double>& depth, double range, const std::vector<std::uint32_t>& order,
                       const DepthBuckets& sorter) {
  ASSERT_EQ(order.size(), depth.size());
  std::vector<bool> seen(depth.size(), false);
  for (std::uint32_t i : order) {
    ASSERT_LT(i, depth.size());
    EXPECT_FALSE(seen[i]);
    seen[i] = true;
  }
  const auto& bucket = sorter.bucketOf();
  for (std::size_t k = 1; k < order.size(); ++k) {
    EXPECT_LE(bucket[k - 1], bucket[k]);
    // Later in the order is never deeper by a whole range or more.
    EXPECT_LT(depth[order[k]] - depth[order[k - 1]], range);
    if (bucket[k - 1] == bucket[k]) EXPECT_LT(order[k - 1], order[k]) << "within a bucket: the given order";
  }
}

TEST(GasDepthBuckets, deepest_bucket_first_and_the_given_order_within_a_bucket) {
  const std::vector<double> depth = {5, 42, 8, 41, 100, -7, 3};
  DepthBuckets sorter;
  std::vector<std::uint32_t> order;
  sorter.sort(depth, 10, order);
  // Buckets (deepest 100): 100 -> 0, 42 and 41 -> 5, 8, 5 and 3 -> 9, -7 -> 10.
  EXPECT_EQ(order, (std::vector<std::uint32_t>{4, 1, 3, 0, 2, 6, 5}));
  EXPECT_EQ(sorter.bucketOf(), (std::vector<std::uint32_t>{0, 5, 5, 9, 9, 9, 10}));
  expectBackToFront(depth, 10, order, sorter);
}

TEST(GasDepthBuckets, many_random_depths_come_out_back_to_front_for_any_range) {
  std::vector<double> depth(5000);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = 2000 * gasUniform(3, i, GasDraw::Depth) - 1000;
  DepthBuckets sorter;
  std::vector<std::uint32_t> order;
  for (double range : {0.001, 1.0, 20.0, 500.0, 1e6}) {
    sorter.sort(depth, range, order);
    expectBackToFront(depth, range, order, sorter);
  }
}

TEST(GasDepthBuckets, no_range_is_one_bucket_and_not_a_number_goes_to_the_back) {
  const std::vector<double> depth = {1, 9, 3};
  DepthBuckets sorter;
  std::vector<std::uint32_t> order;
  for (double range : {0.0, -5.0, std::nan(""), double(INFINITY)}) {
    sorter.sort(depth, range, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 1, 2})) << range;
    EXPECT_EQ(sorter.bucketOf(), (std::vector<std::uint32_t>{0, 0, 0}));
  }
  const std::vector<double> odd = {2, std::nan(""), -INFINITY, 50, INFINITY};
  sorter.sort(odd, 10, order);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{1, 3, 4, 0, 2}));
  sorter.sort({}, 10, order);
  EXPECT_TRUE(order.empty());
  const std::vector<double> none = {std::nan(""), std::nan("")};
  sorter.sort(none, 10, order);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{0, 1}));
}

TEST(GasDepthBuckets, its_work_is_linear_in_the_particles_dense_sparse_or_all_in_one_bucket) {
  DepthBuckets sorter;
  std::vector<std::uint32_t> order;
  for (std::size_t n : {1000u, 10000u, 100000u}) {
    std::vector<double> dense(n), sparse(n), flat(n, 7.0);
    for (std::size_t i = 0; i < n; ++i) {
      dense[i] = 400 * gasUniform(1, i, GasDraw::Depth);
      sparse[i] = 1e9 * gasUniform(2, i, GasDraw::Depth);  // far more buckets than particles
    }
    for (const auto* depth : {&dense, &sparse, &flat}) {
      sorter.sort(*depth, 0.5, order);
      expectBackToFront(*depth, 0.5, order, sorter);
      EXPECT_LE(sorter.work(), 12 * n + 2100) << n;
    }
  }
}

}  // namespace
}  // namespace ink
