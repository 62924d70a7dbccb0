// Damaged copies of every fixture: cut at every length, every byte flipped (as is, and with the
// chunk's CRC made to match again so the damage reaches the deflate and pixel layers), and
// random multi-byte damage. Each must decode within its limits or be refused with a message;
// none may crash or read outside the file (run under the sanitizers to see the last part).
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "core/brush/png_chunks.hpp"
#include "core/brush/png_decode.hpp"
#include "native_tests/brush/png_fixtures.hpp"

namespace ink {
namespace {

using png_test::file;

std::uint32_t be32(const std::string& s, std::size_t at) {
  return std::uint32_t(std::uint8_t(s[at])) << 24 | std::uint32_t(std::uint8_t(s[at + 1])) << 16 |
         std::uint32_t(std::uint8_t(s[at + 2])) << 8 | std::uint8_t(s[at + 3]);
}

/// Rewrites the CRC of every chunk whose framing is intact, so only the content is damaged.
void fixCrcs(std::string& png) {
  for (std::size_t pos = 8; pos + 12 <= png.size();) {
    std::size_t length = be32(png, pos);
    if (length > png.size() - pos - 12) return;
    std::uint32_t crc = pngCrc(reinterpret_cast<const std::uint8_t*>(png.data()) + pos + 4, 4 + length);
    for (int k = 0; k < 4; ++k) png[pos + 8 + length + std::size_t(k)] = char(crc >> (24 - 8 * k));
    pos += 12 + length;
  }
}

/// Decodes and checks the result is either a sound image or a refusal with a reason.
::testing::AssertionResult decodesSoundly(const std::string& png, bool* decoded = nullptr) {
  Result<PngImage> image = decodePng(png, 512);
  if (decoded) *decoded = image.ok();
  bool sound = !image.error().empty();
  if (image) {
    const PngImage& i = image.value();
    sound = i.width >= 1 && i.width <= 512 && i.height >= 1 && i.height <= 512 &&
            i.rgba.size() == std::size_t(i.width) * std::size_t(i.height) * 4;
  }
  if (sound) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << (image.ok() ? "an image of the wrong size" : "a refusal without a reason");
}

std::vector<std::string> smallFixtures() {
  std::vector<std::string> names;
  for (const auto& f : png_test::fixtures())
    if (f.width * f.height <= 64 * 64) names.push_back(f.name + ".png");
  return names;
}

TEST(PngDamage, every_cut_of_every_fixture_is_refused) {
  for (const std::string& name : smallFixtures()) {
    const std::string png = file(name);
    for (std::size_t n = 0; n < png.size(); ++n) {
      Result<PngImage> image = decodePng(png.substr(0, n), 512);
      ASSERT_FALSE(image.ok()) << name << " cut at " << n;
      ASSERT_FALSE(image.error().empty()) << name << " cut at " << n;
    }
  }
}

TEST(PngDamage, every_flipped_byte_is_caught_by_a_check) {
  // The signature, chunk lengths, types and CRCs between them guard every byte of a PNG.
  for (const std::string& name : smallFixtures()) {
    const std::string png = file(name);
    for (std::size_t i = 0; i < png.size(); ++i) {
      std::string bad = png;
      bad[i] = char(bad[i] ^ 0x10);
      Result<PngImage> image = decodePng(bad, 512);
      ASSERT_FALSE(image.ok()) << name << " byte " << i;
      ASSERT_FALSE(image.error().empty()) << name << " byte " << i;
    }
  }
}

TEST(PngDamage, flipped_content_under_a_matching_crc_decodes_or_is_refused) {
  int refused = 0, decoded = 0;
  for (const std::string& name : smallFixtures()) {
    const std::string png = file(name);
    for (std::size_t i = 8; i < png.size(); ++i) {
      const unsigned mask = std::array{0x01u, 0x80u, 0xffu}[i % 3];  // low, high and all bits in turn
      std::string bad = png;
      bad[i] = char(std::uint8_t(bad[i]) ^ mask);
      fixCrcs(bad);
      bool ok = false;
      ASSERT_TRUE(decodesSoundly(bad, &ok)) << name << " byte " << i << " ^ " << mask;
      (ok ? decoded : refused)++;
    }
  }
  // Both outcomes happen: flips in pixel literals still decode, flips in codes are refused.
  EXPECT_GT(refused, 300);
  EXPECT_GT(decoded, 300);
}

TEST(PngDamage, random_damage_to_every_fixture_is_handled) {
  std::mt19937 random(6);
  for (const auto& f : png_test::fixtures()) {
    const std::string png = file(f.name + ".png");
    const int rounds = f.width * f.height > 64 * 64 ? 40 : 300;
    for (int r = 0; r < rounds; ++r) {
      std::string bad = png;
      int hits = 1 + int(random() % 8);
      for (int k = 0; k < hits; ++k) bad[8 + random() % (bad.size() - 8)] = char(random());
      if (r % 2 == 0) fixCrcs(bad);
      ASSERT_TRUE(decodesSoundly(bad)) << f.name << " round " << r;
    }
  }
}

}  // namespace
}  // namespace ink
