// The JSON cursor: numbers convert exactly as a correctly rounded parser would, strings decode
// escapes and refuse malformed UTF-8, nesting is bounded.
#include <random>

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "core/io/json_cursor.hpp"
#include "core/io/text_out.hpp"

namespace ink::io {

namespace {
JsonNumber number(std::string_view text) {
  JsonCursor c(text, 8);
  JsonNumber n;
  EXPECT_TRUE(c.readNumber(n)) << text << ": " << c.textError();
  return n;
}
std::string decoded(std::string_view json) {
  JsonCursor c(json, 8);
  std::string s;
  EXPECT_TRUE(c.readString(&s)) << c.textError();
  return s;
}
bool readsAsString(std::string_view json) {
  JsonCursor c(json, 8);
  return c.readString(nullptr);
}
}  // namespace

// The reference is strtod/strtof (correctly rounded in glibc and musl); emscripten 3.1.6's
// libc++ has no floating-point from_chars.
TEST(JsonCursor, fast_number_path_agrees_with_strtod) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<long long> steps(-2'000'000'000'000LL, 2'000'000'000'000LL);
  char buf[32];
  for (int i = 0; i < 20000; ++i) {
    for (int decimals : {3, 4}) {
      char* end = TextOut::writeGrid(buf, steps(rng) / (decimals == 4 ? 1000 : 1), decimals);
      std::string_view text(buf, std::size_t(end - buf));
      double fast = 0, reference = 0;
      float fastF = 0, referenceF = 0;
      ASSERT_TRUE(toDouble(number(text), fast));
      std::string copy(text);
      reference = std::strtod(copy.c_str(), nullptr);
      ASSERT_EQ(fast, reference) << text;
      ASSERT_TRUE(toFloat(number(text), fastF));
      referenceF = std::strtof(copy.c_str(), nullptr);
      ASSERT_EQ(fastF, referenceF) << text;
    }
  }
}

TEST(JsonCursor, exponents_and_long_numbers_take_the_exact_slow_path) {
  double v = 0;
  ASSERT_TRUE(toDouble(number("1.5e3"), v));
  EXPECT_EQ(v, 1500.0);
  ASSERT_TRUE(toDouble(number("0.1000000000000000055511151231257827"), v));
  EXPECT_EQ(v, 0.1);
  ASSERT_TRUE(toDouble(number("-12345678901234567890123"), v));
  EXPECT_EQ(v, -12345678901234567890123.0);
  EXPECT_FALSE(toDouble(number("1e999"), v));
  float f = 0;
  EXPECT_FALSE(toFloat(number("1e39"), f));
}

TEST(JsonCursor, integers_are_only_numbers_written_as_integers) {
  std::int64_t v = 0;
  EXPECT_TRUE(toInteger(number("-42"), v));
  EXPECT_EQ(v, -42);
  EXPECT_FALSE(toInteger(number("42.0"), v));
  EXPECT_FALSE(toInteger(number("4e1"), v));
  EXPECT_FALSE(toInteger(number("99999999999999999999"), v));
}

TEST(JsonCursor, number_grammar_is_strict) {
  for (std::string_view bad : {"01", "-", "1.", ".5", "1e", "-x"}) {
    JsonCursor c(bad, 8);
    JsonNumber n;
    bool whole = c.readNumber(n) && c.atEnd();
    EXPECT_FALSE(whole) << bad;
  }
}

TEST(JsonCursor, strings_decode_escapes_and_surrogate_pairs) {
  EXPECT_EQ(decoded(R"("a\"b\\c\/d\n\t")"), "a\"b\\c/d\n\t");
  EXPECT_EQ(decoded(R"("\u00e9\u20ac")"), "\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(decoded(R"("\ud83d\ude00")"), "\xF0\x9F\x98\x80");
  EXPECT_EQ(decoded("\"caf\xC3\xA9\""), "caf\xC3\xA9");
}

TEST(JsonCursor, malformed_strings_are_refused) {
  EXPECT_FALSE(readsAsString("\"abc"));
  EXPECT_FALSE(readsAsString("\"a\x01z\""));
  EXPECT_FALSE(readsAsString("\"\xC0\xAF\""));          // overlong '/'
  EXPECT_FALSE(readsAsString("\"\xED\xA0\x80\""));      // encoded surrogate
  EXPECT_FALSE(readsAsString("\"\xF4\x90\x80\x80\""));  // beyond U+10FFFF
  EXPECT_FALSE(readsAsString(R"("\x")"));
  EXPECT_FALSE(readsAsString(R"("\udc00")"));
  EXPECT_TRUE(readsAsString("\"\xF4\x8F\xBF\xBF\""));   // U+10FFFF itself is fine
}

TEST(JsonCursor, nesting_stops_at_the_limit_with_its_offset) {
  JsonCursor ok("[[[[1]]]]", 4);
  EXPECT_TRUE(ok.skipValue());
  JsonCursor deep("[[[[[1]]]]]", 4);
  EXPECT_FALSE(deep.skipValue());
  EXPECT_EQ(deep.textError(), "nesting deeper than 4 levels at byte 4");
}

TEST(JsonCursor, grid_text_is_short_and_exact) {
  char buf[32];
  auto text = [&](std::int64_t steps, int decimals) {
    return std::string(buf, TextOut::writeGrid(buf, steps, decimals));
  };
  EXPECT_EQ(text(12500, 3), "12.5");
  EXPECT_EQ(text(-3000, 3), "-3");
  EXPECT_EQ(text(401, 4), "0.0401");
  EXPECT_EQ(text(0, 4), "0");
  EXPECT_EQ(text(-1, 3), "-0.001");
  EXPECT_EQ(text(-1'000'000'000'000, 3), "-1000000000");
}

}  // namespace ink::io
