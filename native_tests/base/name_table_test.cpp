#include "core/base/name_table.hpp"

#include <gtest/gtest.h>

namespace ink {
namespace {

enum class Fruit { Apple, Pear, Plum };
constexpr NameTable<Fruit, 3> kFruitNames{"the fruit", {{{Fruit::Apple, "apple"}, {Fruit::Pear, "pear"}, {Fruit::Plum, "plum"}}}};
constexpr NameTable<Fruit, 1> kOnlyApple{"the fruit", {{{Fruit::Apple, "apple"}}}};

}  // namespace

TEST(NameTable, names_and_parses_every_entry_both_ways) {
  for (Fruit f : {Fruit::Apple, Fruit::Pear, Fruit::Plum}) {
    Result<Fruit> back = kFruitNames.parse(kFruitNames.name(f));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(back.value(), f);
  }
  static_assert(kFruitNames.name(Fruit::Pear) == "pear");
}

TEST(NameTable, a_refusal_lists_exactly_the_accepted_names) {
  EXPECT_EQ(kFruitNames.parse("kiwi").error(), "the fruit is 'apple', 'pear' or 'plum', not 'kiwi'");
  EXPECT_EQ(kOnlyApple.parse("").error(), "the fruit is 'apple', not ''");
  EXPECT_EQ(kOnlyApple.name(Fruit::Plum), "");
}

TEST(NameTable, names_are_matched_exactly) {
  EXPECT_FALSE(kFruitNames.parse("Apple").ok());
  EXPECT_FALSE(kFruitNames.parse("apple ").ok());
}

}  // namespace ink
