#pragma once
// Small brush tip PNGs built by the tests, so they know every pixel.
#include <cstddef>
#include <cstdint>
#include <string>

namespace ink::test {

/// A valid 2 x 1 RGBA PNG (stored deflate block), written here so the test knows its pixels;
/// `padding` bytes of an ancillary text chunk make the file as large as a test needs.
inline std::string tinyPng(std::uint8_t shade, std::size_t padding = 0) {
  auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  auto crc = [](const std::string& s) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : s) {
      c ^= b;
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1)));
    }
    return ~c;
  };
  auto chunk = [&](const std::string& type, const std::string& data) {
    return be32(std::uint32_t(data.size())) + type + data + be32(crc(type + data));
  };
  std::string raw = std::string(1, '\0') + std::string{char(shade), 0, 0, char(255), 0, char(shade), 0, char(128)};
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  std::string z = std::string("\x78\x01\x01\x09\x00\xf6\xff", 7) + raw + be32(b << 16 | a);
  std::string ihdr = be32(2) + be32(1) + std::string{8, 6, 0, 0, 0};
  std::string text = padding ? chunk("tEXt", std::string("Comment", 8) + std::string(padding, 'x')) : "";
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + text + chunk("IDAT", z) + chunk("IEND", "");
}

}  // namespace ink::test
