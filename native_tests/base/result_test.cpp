#include "core/base/result.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ink {
namespace {

Result<int> doubled(int x) {
  if (x < 0) return refuse("a count is never negative, not " + std::to_string(x));
  return 2 * x;
}

Result<> only(bool allowed) {
  if (!allowed) return refuse("not allowed");
  return {};
}

}  // namespace

TEST(Result, holds_the_value_of_a_call_that_was_done) {
  Result<int> r = doubled(21);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(bool(r));
  EXPECT_EQ(r.value(), 42);
  EXPECT_EQ(r.error(), "");
}

TEST(Result, holds_the_message_of_a_refusal_and_no_value) {
  Result<int> r = doubled(-3);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "a count is never negative, not -3");
  EXPECT_EQ(r.valueOr(7), 7);
}

TEST(Result, a_refusal_passes_on_to_a_call_of_another_type) {
  Result<int> inner = doubled(-1);
  Result<std::string> outer = inner.refusal();
  EXPECT_FALSE(outer.ok());
  EXPECT_EQ(outer.error(), inner.error());
}

TEST(Result, without_its_value_a_result_is_only_done_or_refused) {
  const Result<int> done = doubled(2), refused = doubled(-2);
  EXPECT_TRUE(done.withoutValue().ok());
  EXPECT_FALSE(refused.withoutValue().ok());
  EXPECT_EQ(refused.withoutValue().error(), refused.error());
}

TEST(Result, a_call_without_a_value_is_done_or_refused) {
  EXPECT_TRUE(only(true).ok());
  EXPECT_EQ(only(false).error(), "not allowed");
}

}  // namespace ink
