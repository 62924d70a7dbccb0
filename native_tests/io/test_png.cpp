#include "test_png.hpp"

#include <algorithm>
#include <cmath>

namespace ink::test {

namespace {
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t table[256];
  for (std::uint32_t n = 0; n < 256; ++n) {
    std::uint32_t c = n;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[n] = c;
  }
  std::uint32_t c = 0xFFFFFFFFu;
  for (char b : bytes) c = table[(c ^ std::uint8_t(b)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void be32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += char((v >> shift) & 0xFF);
}

void chunk(std::string& out, const char* type, const std::string& data) {
  be32(out, std::uint32_t(data.size()));
  std::string typed = std::string(type, 4) + data;
  out += typed;
  be32(out, crc32(typed));
}

// zlib stream of stored (uncompressed) deflate blocks.
std::string zlibStored(const std::string& raw) {
  std::string out = "\x78\x01";
  std::size_t at = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    const bool last = at + n == raw.size();
    out += char(last ? 1 : 0);
    out += char(n & 0xFF);
    out += char(n >> 8);
    out += char(~n & 0xFF);
    out += char((~n >> 8) & 0xFF);
    out += raw.substr(at, n);
    at += n;
  } while (at < raw.size());
  std::uint32_t a = 1, b = 0;
  for (char c : raw) {
    a = (a + std::uint8_t(c)) % 65521;
    b = (b + a) % 65521;
  }
  be32(out, b << 16 | a);
  return out;
}
}  // namespace

std::string encodePng(int width, int height, const std::vector<std::uint8_t>& rgba) {
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header;
  be32(header, std::uint32_t(width));
  be32(header, std::uint32_t(height));
  header += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, no filter, no interlace
  chunk(png, "IHDR", header);
  std::string rows;
  for (int y = 0; y < height; ++y) {
    rows += '\0';  // filter type None
    for (int x = 0; x < width * 4; ++x) rows += char(rgba[std::size_t(y * width * 4 + x)]);
  }
  chunk(png, "IDAT", zlibStored(rows));
  chunk(png, "IEND", "");
  return png;
}

std::string dotPng(int width, int height) {
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double dx = (x + 0.5) / width - 0.5, dy = (y + 0.5) / height - 0.5;
      auto a = std::uint8_t(std::clamp(255.0 * (1 - 2 * std::sqrt(dx * dx + dy * dy)), 0.0, 255.0));
      rgba.insert(rgba.end(), {255, 255, 255, a});
    }
  return encodePng(width, height, rgba);
}

}  // namespace ink::test
