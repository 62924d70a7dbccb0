#include "core/export/coverage_png.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace ink {

namespace {

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (char b : bytes) crc = table[(crc ^ std::uint8_t(b)) & 0xff] ^ (crc >> 8);
  return ~crc;
}

void putBigEndian(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += char((v >> shift) & 0xff);
}

void chunk(std::string& out, const char type[5], const std::string& data) {
  putBigEndian(out, std::uint32_t(data.size()));
  std::string typed(type, 4);
  typed += data;
  out += typed;
  putBigEndian(out, crc32(typed));
}

// zlib stream of `raw` in stored blocks (at most 65,535 bytes each), with its Adler-32.
std::string storedZlib(const std::string& raw) {
  std::string out{"\x78\x01", 2};
  std::uint32_t a = 1, b = 0;
  for (char c : raw) {
    a = (a + std::uint8_t(c)) % 65521;
    b = (b + a) % 65521;
  }
  std::size_t at = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
    out += char(at + n == raw.size() ? 1 : 0);  // BFINAL on the last block, BTYPE 00 (stored)
    out += char(n & 0xff);
    out += char(n >> 8);
    out += char(~n & 0xff);
    out += char((~n >> 8) & 0xff);
    out.append(raw, at, n);
    at += n;
  } while (at < raw.size());
  putBigEndian(out, (b << 16) | a);
  return out;
}

char channel(float v) { return char(std::lround(std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

std::string coveragePng(int width, int height, std::span<const std::uint8_t> coverage, const Rgba& colour) {
  assert(width > 0 && height > 0 && coverage.size() == std::size_t(width) * std::size_t(height));
  std::string png{"\x89PNG\r\n\x1a\n", 8};
  std::string header;
  putBigEndian(header, std::uint32_t(width));
  putBigEndian(header, std::uint32_t(height));
  header += {8, 3, 0, 0, 0};  // 8 bits, indexed colour, deflate, adaptive filters, not interlaced
  chunk(png, "IHDR", header);
  std::string palette, alpha;
  for (int i = 0; i < 256; ++i) {
    palette += channel(colour.r);
    palette += channel(colour.g);
    palette += channel(colour.b);
    alpha += char(i);
  }
  chunk(png, "PLTE", palette);
  chunk(png, "tRNS", alpha);
  std::string raw;
  raw.reserve(std::size_t(height) * (std::size_t(width) + 1));
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter: none
    raw.append(reinterpret_cast<const char*>(coverage.data()) + std::size_t(y) * std::size_t(width), std::size_t(width));
  }
  chunk(png, "IDAT", storedZlib(raw));
  chunk(png, "IEND", "");
  return png;
}

}  // namespace ink
