// The PNG decoder against fixtures whose pixels were worked out by the script that wrote them
// (native_tests/data/tips/make_tips.py): every colour type and bit depth, palettes with tRNS,
// colour keys, Adam7, all filter types, stored / fixed / dynamic deflate, split IDAT.
#include <gtest/gtest.h>

#include "core/brush/png_decode.hpp"
#include "native_tests/brush/png_fixtures.hpp"

namespace ink {
namespace {

using png_test::file;

TEST(PngDecode, every_fixture_decodes_to_the_pixels_its_script_wrote) {
  const auto list = png_test::fixtures();
  ASSERT_GE(list.size(), 20u);
  for (const auto& f : list) {
    SCOPED_TRACE(f.name);
    Result<PngImage> image = decodePng(file(f.name + ".png"), 512);
    ASSERT_TRUE(image.ok()) << image.error();
    EXPECT_EQ(image.value().width, f.width);
    EXPECT_EQ(image.value().height, f.height);
    ASSERT_EQ(image.value().rgba.size(), std::size_t(f.width) * f.height * 4);
    std::string expected = file(f.name + ".rgba");
    if (!expected.empty()) {
      ASSERT_EQ(expected.size(), image.value().rgba.size());
      for (std::size_t i = 0; i < expected.size(); ++i)
        ASSERT_EQ(int(image.value().rgba[i]), int(std::uint8_t(expected[i])))
            << "pixel (" << i / 4 % f.width << ", " << i / 4 / f.width << ") channel " << i % 4;
    }
    EXPECT_EQ(png_test::fnv1a64(image.value().rgba), f.hash);
  }
}

TEST(PngDecode, pixels_built_in_the_test_come_back_exactly) {
  const int w = 7, h = 5;
  std::vector<std::uint8_t> rgba;
  for (int i = 0; i < w * h * 4; ++i) rgba.push_back(std::uint8_t(i * 37 + 11));
  Result<PngImage> image = decodePng(png_test::rgbaPng(w, h, rgba), 512);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image.value().rgba, rgba);
}

TEST(PngDecode, image_data_in_many_small_stored_blocks_joins_up) {
  const int w = 16, h = 16;
  std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = std::uint8_t(i ^ (i >> 3));
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw += '\0';
    raw.append(reinterpret_cast<const char*>(rgba.data()) + std::size_t(y) * w * 4, std::size_t(w) * 4);
  }
  std::string png = png_test::kSignature + png_test::chunk("IHDR", png_test::ihdr(w, h, 8, 6)) +
                    png_test::chunk("IDAT", png_test::storedZlib(raw, 5)) + png_test::chunk("IEND", "");
  Result<PngImage> image = decodePng(png, 512);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image.value().rgba, rgba);
}

TEST(PngDecode, an_empty_stored_block_is_allowed_between_others) {
  std::string raw = std::string(1, '\0') + "\x10\x20\x30\x40";
  std::string z = "\x78\x01";
  z += std::string("\x00\x00\x00\xff\xff", 5);  // an empty, not-last stored block
  z += std::string("\x01\x05\x00\xfa\xff", 5) + raw;
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  z += png_test::be32(b << 16 | a);
  std::string png = png_test::kSignature + png_test::chunk("IHDR", png_test::ihdr(1, 1, 8, 6)) +
                    png_test::chunk("IDAT", z) + png_test::chunk("IEND", "");
  Result<PngImage> image = decodePng(png, 512);
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image.value().rgba, (std::vector<std::uint8_t>{0x10, 0x20, 0x30, 0x40}));
}

}  // namespace
}  // namespace ink
