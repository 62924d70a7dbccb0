// makeTip: a valid PNG within the limits becomes a tip (its bytes kept verbatim, pixels
// decoded); anything else is refused with a message that states the limit it broke.
#include <gtest/gtest.h>

#include "core/brush/brush_tip.hpp"
#include "native_tests/brush/png_fixtures.hpp"

namespace ink {
namespace {

using namespace png_test;

TEST(TipLimits, a_valid_png_becomes_a_tip_keeping_its_bytes) {
  std::vector<std::uint8_t> rgba = {10, 20, 30, 40, 50, 60, 70, 80};
  std::string png = rgbaPng(2, 1, rgba);
  Result<BrushTip> r = makeTip("t7", "grain.png", png);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().id, "t7");
  EXPECT_EQ(r.value().name, "grain.png");
  EXPECT_EQ(r.value().png, png);
  EXPECT_EQ(r.value().width, 2);
  EXPECT_EQ(r.value().height, 1);
  EXPECT_EQ(r.value().rgba, rgba);
}

TEST(TipLimits, the_largest_tip_allowed_is_512_px_square) {
  Result<BrushTip> r = makeTip("t1", "soft", file("soft_tip_512.png"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().width, kMaxTipSide);
  EXPECT_EQ(r.value().height, kMaxTipSide);
  std::vector<std::uint8_t> wide(std::size_t(kMaxTipSide + 1) * 4, 255);
  Result<BrushTip> big = makeTip("t2", "wide", rgbaPng(kMaxTipSide + 1, 1, wide));
  EXPECT_FALSE(big.ok());
  EXPECT_EQ(big.error(), "a brush tip can be at most 512 x 512 px (this image is 513 x 1)");
}

TEST(TipLimits, a_file_over_2_mib_is_refused_before_it_is_read) {
  // A valid small PNG padded with an ancillary chunk past the limit: only the size refuses it.
  std::string padded = kSignature + chunk("IHDR", ihdr(1, 1, 8, 6)) + chunk("zzZz", std::string(kMaxTipFileBytes, 'x')) +
                       chunk("IDAT", storedZlib(std::string(5, '\0'))) + chunk("IEND", "");
  Result<BrushTip> r = makeTip("t1", "huge", padded);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "a brush tip file can be at most 2 MiB (this one is 2.01 MiB)");
  std::string junk(3u << 20, 'x');
  EXPECT_EQ(makeTip("t1", "junk", junk).error(), "a brush tip file can be at most 2 MiB (this one is 3 MiB)");
}

TEST(TipLimits, a_refused_tip_carries_nothing) {
  for (const std::string& bad : {std::string("not a png at all"), std::string("\x89PNG", 4), std::string()}) {
    Result<BrushTip> r = makeTip("t1", "bad", bad);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_EQ(makeTip("t1", "x", std::string("\x89PNG", 4)).error(), "truncated PNG: it ends inside the signature");
  EXPECT_EQ(makeTip("t1", "x", "BM6\x00\x0c").error(), "not a PNG file");
}

}  // namespace
}  // namespace ink
