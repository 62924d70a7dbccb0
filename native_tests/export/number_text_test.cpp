// Numbers as the exported files write them, and base64 for embedded images.
#include <gtest/gtest.h>

#include <cmath>

#include "core/export/base64_text.hpp"
#include "core/export/number_text.hpp"

namespace ink {
namespace {
std::string text(double v, int decimals = kCoordinateDecimals) {
  std::string out;
  appendNumber(out, v, decimals);
  return out;
}
}  // namespace

TEST(NumberText, fixed_decimals_without_trailing_zeros_or_negative_zero) {
  EXPECT_EQ(text(12.5), "12.5");
  EXPECT_EQ(text(3), "3");
  EXPECT_EQ(text(-0.25), "-0.25");
  EXPECT_EQ(text(1.005001), "1.01");
  EXPECT_EQ(text(2.999), "3");
  EXPECT_EQ(text(-0.001), "0");
  EXPECT_EQ(text(0.12345678, kFactorDecimals), "0.1235");
  EXPECT_EQ(text(1280), "1280");
  EXPECT_EQ(text(NAN), "0");
  EXPECT_EQ(text(INFINITY), "0");
  EXPECT_EQ(text(123456.789), "123456.79");
  EXPECT_EQ(text(-1.5), "-1.5");
  EXPECT_EQ(text(0.05), "0.05") << "leading zeros of the fraction kept";
  EXPECT_EQ(text(7.0001, kFactorDecimals), "7.0001");
  EXPECT_EQ(text(1e300), "1000000000000") << "bounded";
}

TEST(Base64Text, encodes_rfc_4648_vectors) {
  EXPECT_EQ(base64Of(""), "");
  EXPECT_EQ(base64Of("f"), "Zg==");
  EXPECT_EQ(base64Of("fo"), "Zm8=");
  EXPECT_EQ(base64Of("foo"), "Zm9v");
  EXPECT_EQ(base64Of("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Of(std::string("\xff\xfe\x00", 3)), "//4A");
}

}  // namespace ink
