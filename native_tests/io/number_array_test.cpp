// The cursor's fast path for arrays of numbers (JsonCursor::numberArray) and the stroke writer's
// number formatting: the fast path takes every well-formed array, spaces and exponents included,
// and gives back every other one untouched for the careful reader to refuse; the formatter
// writes what a plain decimal formatter writes.
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/io/json_cursor.hpp"
#include "core/io/project_json.hpp"
#include "core/io/text_out.hpp"

namespace ink::io {

namespace {
std::vector<std::string> fastNumbers(std::string_view json, std::size_t limit = 100, int depth = 8) {
  JsonCursor c(json, depth);
  std::vector<JsonNumber> numbers;
  std::vector<std::string> out;
  if (!c.numberArray(numbers, limit)) {
    EXPECT_EQ(c.offset(), 0u) << json;
    EXPECT_EQ(c.textError(), "") << json;
    return {"refused"};
  }
  EXPECT_TRUE(c.atEnd()) << json;
  for (const JsonNumber& n : numbers) out.emplace_back(n.text);
  return out;
}
using Texts = std::vector<std::string>;
}  // namespace

TEST(NumberArray, reads_compact_and_spaced_arrays_with_every_kind_of_number) {
  EXPECT_EQ(fastNumbers("[1,-2.5,0,0.125]"), (Texts{"1", "-2.5", "0", "0.125"}));
  EXPECT_EQ(fastNumbers(" [ 1 ,\n\t-2.5e3 , 1E-2\r\n]  "), (Texts{"1", "-2.5e3", "1E-2"}));
  EXPECT_EQ(fastNumbers("[]"), Texts{});
  EXPECT_EQ(fastNumbers("[ \n ]"), Texts{});
  EXPECT_EQ(fastNumbers("[123456789012345678901234567890]"), (Texts{"123456789012345678901234567890"}));
}

TEST(NumberArray, leaves_anything_else_to_the_careful_reader_with_the_cursor_unmoved) {
  for (const char* bad : {"[1,]", "[,1]", "[1 2]", "[01]", "[1.]", "[-]", "[1e]", "[true]", "[\"1\"]",
                          "[null]", "[[1]]", "[1", "[1,", "{\"a\":1}", "1", "", "[+1]", "[.5]", "[NaN]"})
    EXPECT_EQ(fastNumbers(bad), Texts{"refused"}) << bad;
}

TEST(NumberArray, refuses_more_than_its_limit_and_deeper_than_the_nesting_limit) {
  EXPECT_EQ(fastNumbers("[1,2,3]", 3), (Texts{"1", "2", "3"}));
  EXPECT_EQ(fastNumbers("[1,2,3,4]", 3), Texts{"refused"});
  EXPECT_EQ(fastNumbers("[1]", 100, 1), Texts{"1"});
  EXPECT_EQ(fastNumbers("[1]", 100, 0), Texts{"refused"});
}

TEST(NumberArray, a_file_spaced_out_with_exponents_loads_as_its_compact_form) {
  const std::string compact = R"({"format":"inkbetween","version":7,"strokes":[{"id":"s1","path":{"points":[1.5,2,3,4,5,6,7,8],"widths":[2,2,2,2],"alphas":[1,1,1,0.5]},"samples":[10,20,0.5,0,0,0,11,21,0.25,-5,5,4.167]}]})";
  const std::string spaced = R"({"format":"inkbetween","version":7,"strokes":[{"id":"s1","path":{"points":[ 15e-1, 2 ,3,4,5,6,7,8 ],"widths":[2e0,2,2,2],"alphas":[1,1,1,5E-1]},"samples":[
    10, 20, 0.5, 0, 0, 0,
    11, 21, 0.25, -5, 5, 4167e-3
  ]}]})";
  LoadResult a = loadProject(compact), b = loadProject(spaced);
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(a.value(), b.value());
}

TEST(GridFormatter, writes_what_a_plain_decimal_formatter_writes) {
  // The reference: %.*f of the exact decimal steps / 10^d, trailing zeros and point dropped.
  auto reference = [](std::int64_t steps, int decimals) {
    const bool negative = steps < 0;
    std::uint64_t a = negative ? ~std::uint64_t(steps) + 1 : std::uint64_t(steps);
    std::uint64_t scale = 1;
    for (int i = 0; i < decimals; ++i) scale *= 10;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%llu.%0*llu", negative ? "-" : "", (unsigned long long)(a / scale), decimals,
                  (unsigned long long)(a % scale));
    std::string s = buf;
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
    return s;
  };
  std::mt19937_64 rng(5);
  std::vector<std::int64_t> steps = {0, 1, -1, 9, 10, 99, 100, 999, 1000, 1001, 9999, 10000, 10001, 120, 1200, 12000,
                                     4294967295, 4294967296, -4294967296, 1'000'000'000'000, -1'000'000'000'000,
                                     INT64_MAX, INT64_MIN + 1};
  for (int i = 0; i < 200000; ++i) {
    const int bits = int(rng() % 63) + 1;
    const std::int64_t v = std::int64_t(rng() >> (64 - bits));
    steps.push_back(i % 2 ? v : -v);
  }
  for (int decimals : {3, 4, 6}) {
    char buf[64];
    for (std::int64_t s : steps) {
      std::string written(buf, TextOut::writeGrid(buf, s, decimals));
      ASSERT_EQ(written, reference(s, decimals)) << s << " at " << decimals << " decimals";
    }
  }
}

}  // namespace ink::io
