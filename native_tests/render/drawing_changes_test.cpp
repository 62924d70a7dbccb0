#include "core/render/drawing_changes.hpp"

#include <gtest/gtest.h>

namespace ink {

TEST(DrawingChanges, gives_the_steps_from_any_view_it_connects_to_the_latest) {
  DrawingChanges c;
  c.reset(4);
  const DrawingStep a{{1}, {1}}, b{{}, {7}}, d{{2}, {}};
  c.add(5, std::span<const DrawingStep>(&a, 1));
  c.add(6, {});
  const DrawingStep bd[2] = {b, d};
  c.add(8, bd);
  ASSERT_TRUE(c.since(4));
  EXPECT_EQ(c.since(4)->size(), 3u);
  EXPECT_EQ((*c.since(5))[0], b);
  EXPECT_EQ(c.since(6)->size(), 2u);
  EXPECT_TRUE(c.since(8)->empty());
  EXPECT_FALSE(c.since(3));  // before what it knows
  EXPECT_FALSE(c.since(9));  // a view it never made
  c.reset(9);
  EXPECT_FALSE(c.since(8));
  EXPECT_TRUE(c.since(9)->empty());
}

TEST(DrawingChanges, forgets_what_lies_too_far_back) {
  DrawingChanges c;
  c.reset(1);
  const DrawingStep s{{0}, {0}};
  for (std::uint64_t r = 2; r < 2 + DrawingChanges::kMaxSteps + 1; ++r) c.add(r, std::span<const DrawingStep>(&s, 1));
  EXPECT_FALSE(c.since(1));
  EXPECT_TRUE(c.since(c.revision()));
  ASSERT_TRUE(c.since(c.revision() - 10));
  EXPECT_EQ(c.since(c.revision() - 10)->size(), 10u);
}

}  // namespace ink
