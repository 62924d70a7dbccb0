// Every way the PNG layer refuses a file, each with the message the animator sees. Images are
// built here from known parts (png_fixtures.hpp), so each test breaks exactly one thing.
#include <gtest/gtest.h>

#include "core/brush/png_decode.hpp"
#include "native_tests/brush/png_fixtures.hpp"

namespace ink {
namespace {

using namespace png_test;

std::string refusal(const std::string& png) {
  Result<PngImage> image = decodePng(png, 512);
  EXPECT_FALSE(image.ok());
  return image.error();
}

/// A PNG of `header` (IHDR bytes) with these chunks between IHDR and IEND.
std::string png(const std::string& header, const std::string& middle) {
  return kSignature + chunk("IHDR", header) + middle + chunk("IEND", "");
}

/// One 2 x 1 RGBA8 row's image data (filter byte `filter`).
std::string rgbaRow(char filter = 0) { return chunk("IDAT", storedZlib(std::string(1, filter) + std::string(8, '\x7f'))); }

TEST(PngRefusal, a_file_without_the_signature_is_not_a_png) {
  EXPECT_EQ(refusal(""), "not a PNG file");
  EXPECT_EQ(refusal("GIF89a\x01\x00\x01\x00"), "not a PNG file");
  std::string good = png(ihdr(2, 1, 8, 6), rgbaRow());
  ASSERT_TRUE(decodePng(good, 512).ok());
  good[1] = 'Q';
  EXPECT_EQ(refusal(good), "not a PNG file");
}

TEST(PngRefusal, a_file_cut_short_is_truncated) {
  std::string good = png(ihdr(2, 1, 8, 6), rgbaRow());
  EXPECT_EQ(refusal(good.substr(0, good.size() - 12)), "truncated PNG: it ends before IEND");
  EXPECT_EQ(refusal(good.substr(0, good.size() - 14)), "truncated PNG: a chunk runs past the end of the file");
  EXPECT_EQ(refusal(kSignature), "truncated PNG: it ends before IEND");
}

TEST(PngRefusal, a_chunk_whose_crc_does_not_match_is_corrupt) {
  std::string good = png(ihdr(2, 1, 8, 6), rgbaRow());
  std::string bad = good;
  bad[8 + 8 + 3] ^= 1;  // a byte of IHDR's width
  EXPECT_EQ(refusal(bad), "corrupt PNG: bad CRC in chunk IHDR");
  bad = good;
  bad[good.size() - 12 - 1] ^= 0x40;  // the last byte of IDAT's CRC
  EXPECT_EQ(refusal(bad), "corrupt PNG: bad CRC in chunk IDAT");
}

TEST(PngRefusal, the_first_chunk_must_be_a_13_byte_ihdr) {
  EXPECT_EQ(refusal(kSignature + rgbaRow() + chunk("IHDR", ihdr(2, 1, 8, 6)) + chunk("IEND", "")),
            "corrupt PNG: it does not start with IHDR");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6) + "x", rgbaRow())), "corrupt PNG: it does not start with IHDR");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6), chunk("IHDR", ihdr(2, 1, 8, 6)) + rgbaRow())), "corrupt PNG: a second IHDR");
}

TEST(PngRefusal, bad_ihdr_fields_are_named) {
  EXPECT_EQ(refusal(png(ihdr(0, 1, 8, 6), rgbaRow())), "corrupt PNG: bad image size in IHDR");
  EXPECT_EQ(refusal(png(ihdr(2, 0x80000000u, 8, 6), rgbaRow())), "corrupt PNG: bad image size in IHDR");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 5), rgbaRow())), "corrupt PNG: unknown colour type 5 in IHDR");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 2), rgbaRow())), "corrupt PNG: bit depth 4 is not allowed for colour type 2");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 16, 3), rgbaRow())), "corrupt PNG: bit depth 16 is not allowed for colour type 3");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 3, 0), rgbaRow())), "corrupt PNG: bit depth 3 is not allowed for colour type 0");
}

TEST(PngRefusal, methods_other_than_the_standard_ones_are_unsupported) {
  std::string h = ihdr(2, 1, 8, 6);
  h[10] = 1;
  EXPECT_EQ(refusal(png(h, rgbaRow())), "unsupported PNG: compression method 1");
  h = ihdr(2, 1, 8, 6);
  h[11] = 1;
  EXPECT_EQ(refusal(png(h, rgbaRow())), "unsupported PNG: filter method 1");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6, 2), rgbaRow())), "unsupported PNG: interlace method 2");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6), chunk("ZZZZ", "") + rgbaRow())), "unsupported PNG: unknown critical chunk ZZZZ");
}

TEST(PngRefusal, an_unknown_ancillary_chunk_is_skipped) {
  Result<PngImage> image = decodePng(png(ihdr(2, 1, 8, 6), chunk("zzZz", "anything") + rgbaRow()), 512);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image.value().rgba, std::vector<std::uint8_t>(8, 0x7f));
}

TEST(PngRefusal, too_large_is_refused_from_ihdr_before_any_pixel_memory) {
  // 100000 x 100000 RGBA would be 40 GB: the header alone is enough to refuse it.
  EXPECT_EQ(refusal(png(ihdr(100000, 100000, 8, 6), rgbaRow())),
            "a brush tip can be at most 512 x 512 px (this image is 100000 x 100000)");
  EXPECT_EQ(refusal(png(ihdr(513, 1, 8, 6), rgbaRow())), "a brush tip can be at most 512 x 512 px (this image is 513 x 1)");
  EXPECT_EQ(refusal(png(ihdr(1, 513, 8, 6), rgbaRow())), "a brush tip can be at most 512 x 512 px (this image is 1 x 513)");
}

TEST(PngRefusal, palette_images_need_a_plte_that_fits_their_depth) {
  std::string pixels = chunk("IDAT", storedZlib(std::string("\0\x10", 2)));  // 2 x 1, 4-bit indices 1, 0
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 3), pixels)), "corrupt PNG: a palette image without PLTE");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 1, 3), chunk("PLTE", std::string(9, 'a')) + pixels)),
            "corrupt PNG: PLTE has more entries than the bit depth can index");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 3), chunk("PLTE", std::string(8, 'a')) + pixels)), "corrupt PNG: bad PLTE length");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 3), pixels + chunk("PLTE", std::string(6, 'a')))), "corrupt PNG: PLTE after the image data");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 3), chunk("PLTE", std::string(3, 'a')) + pixels)),
            "corrupt PNG: a pixel's palette index is past the end of PLTE");
  Result<PngImage> two = decodePng(png(ihdr(2, 1, 4, 3), chunk("PLTE", "\x01\x02\x03\x04\x05\x06") + pixels), 512);
  ASSERT_TRUE(two.ok()) << two.error();
  EXPECT_EQ(two.value().rgba, (std::vector<std::uint8_t>{4, 5, 6, 255, 1, 2, 3, 255}));
}

TEST(PngRefusal, a_malformed_trns_is_corrupt) {
  std::string pixels = chunk("IDAT", storedZlib(std::string("\0\x10", 2)));
  std::string plte = chunk("PLTE", std::string(6, 'a'));
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 3), chunk("tRNS", "\x01") + plte + pixels)), "corrupt PNG: tRNS before PLTE");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 4, 3), plte + chunk("tRNS", "\x01\x02\x03") + pixels)),
            "corrupt PNG: tRNS has more entries than PLTE");
  std::string grey = chunk("IDAT", storedZlib(std::string("\0\x01\x02", 3)));
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 0), chunk("tRNS", "\x01") + grey)), "corrupt PNG: bad tRNS length");
  EXPECT_EQ(refusal(png(ihdr(1, 1, 8, 2), chunk("tRNS", "\0\0\0\0") + grey)), "corrupt PNG: bad tRNS length");
}

TEST(PngRefusal, no_image_data_is_corrupt) {
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6), "")), "corrupt PNG: no image data (IDAT)");
}

TEST(PngRefusal, a_filter_type_past_paeth_is_corrupt) {
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6), rgbaRow(5))), "corrupt PNG: unknown filter type 5");
}

TEST(PngRefusal, image_data_of_the_wrong_length_is_refused) {
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6), chunk("IDAT", storedZlib(std::string(8, '\0'))))),
            "truncated PNG: image data: it ends before the image does");
  EXPECT_EQ(refusal(png(ihdr(2, 1, 8, 6), chunk("IDAT", storedZlib(std::string(10, '\0'))))),
            "corrupt PNG: image data: more image data than the image holds");
}

}  // namespace
}  // namespace ink
