#include "core/render/range_allocator.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace ink {

TEST(RangeAllocator, hands_out_at_the_end_and_reuses_what_was_given_back_best_fit_first) {
  RangeAllocator a;
  EXPECT_EQ(a.allocate(10), 0u);
  EXPECT_EQ(a.allocate(20), 10u);
  EXPECT_EQ(a.allocate(30), 30u);
  EXPECT_EQ(a.allocate(5), 60u);
  EXPECT_EQ(a.end(), 65u);
  a.release(10, 20);
  a.release(0, 10);  // merges with the range after it: 0..30 free
  EXPECT_EQ(a.freeCount(), 30u);
  a.release(60, 5);  // at the top: the end comes down
  EXPECT_EQ(a.end(), 60u);
  EXPECT_EQ(a.allocate(12), 0u);   // the free 30 split
  EXPECT_EQ(a.allocate(18), 12u);  // the rest, exactly
  EXPECT_EQ(a.freeCount(), 0u);
  EXPECT_EQ(a.allocate(1), 60u);
  EXPECT_EQ(a.allocate(0), 61u);  // nothing taken
  EXPECT_EQ(a.end(), 61u);
}

TEST(RangeAllocator, never_hands_out_an_element_twice) {
  std::mt19937 rng(3);
  RangeAllocator a;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> held;
  std::vector<int> owner;
  for (int step = 0; step < 5000; ++step) {
    if (held.empty() || rng() % 3) {
      const std::uint32_t n = 1 + rng() % 200;
      const std::uint32_t first = a.allocate(n);
      ASSERT_LE(first + n, a.end());
      if (owner.size() < a.end()) owner.resize(a.end(), -1);
      for (std::uint32_t k = first; k < first + n; ++k) {
        ASSERT_EQ(owner[k], -1) << "element " << k << " handed out twice";
        owner[k] = step;
      }
      held.push_back({first, n});
    } else {
      const std::size_t i = rng() % held.size();
      a.release(held[i].first, held[i].second);
      for (std::uint32_t k = held[i].first; k < held[i].first + held[i].second; ++k) owner[k] = -1;
      held.erase(held.begin() + std::ptrdiff_t(i));
    }
    std::uint32_t inUse = 0;
    for (auto [f, n] : held) inUse += n;
    ASSERT_EQ(inUse + a.freeCount(), a.end());
  }
  for (auto [f, n] : held) a.release(f, n);
  EXPECT_EQ(a.end(), 0u);
  EXPECT_EQ(a.freeCount(), 0u);
}

}  // namespace ink
