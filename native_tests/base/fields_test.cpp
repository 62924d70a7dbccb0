#include "core/base/fields.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace ink {
namespace {

struct Listed {
  std::string id;
  double size = 0;
  static constexpr auto fields() { return std::tuple{field("id", &Listed::id), field("size", &Listed::size)}; }
};

struct DescribedElsewhere {
  int count = 0;
};
constexpr auto fieldsOf(const DescribedElsewhere*) { return std::tuple{field("count", &DescribedElsewhere::count)}; }

struct Plain {
  int x = 0;
};

template <class T>
std::vector<std::string> namesOf(const T& v) {
  std::vector<std::string> names;
  forEachField(v, [&](std::string_view name, const auto&) { names.emplace_back(name); });
  return names;
}

}  // namespace

TEST(Fields, a_type_that_lists_its_fields_is_walked_in_order) {
  Listed v{"p3", 2.5};
  EXPECT_EQ(namesOf(v), (std::vector<std::string>{"id", "size"}));
  double total = 0;
  forEachField(v, [&](std::string_view, const auto& value) {
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) total += value;
  });
  EXPECT_EQ(total, 2.5);
}

TEST(Fields, a_type_described_from_above_is_walked_too_and_fields_can_be_written) {
  DescribedElsewhere v;
  forEachField(v, [](std::string_view, auto& value) { value = 7; });
  EXPECT_EQ(v.count, 7);
  EXPECT_EQ(namesOf(v), (std::vector<std::string>{"count"}));
}

TEST(Fields, only_described_types_are_described) {
  static_assert(Described<Listed>);
  static_assert(Described<DescribedElsewhere>);
  static_assert(!Described<Plain>);
}

}  // namespace ink
