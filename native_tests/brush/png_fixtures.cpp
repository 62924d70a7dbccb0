#include "native_tests/brush/png_fixtures.hpp"

#include <fstream>
#include <iterator>
#include <sstream>

namespace ink::png_test {

namespace {
const std::string kDir = std::string(INK_SOURCE_DIR) + "/native_tests/data/tips/";

// Bitwise CRC-32 (no table), so the test does not share the decoder's code.
std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : s) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1)));
  }
  return ~c;
}

std::uint32_t adler32(const std::string& s) {
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : s) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  return b << 16 | a;
}
}  // namespace

std::vector<Fixture> fixtures() {
  std::vector<Fixture> list;
  std::istringstream in(file("fixtures.txt"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    Fixture f;
    words >> f.name >> f.width >> f.height >> f.hash;
    list.push_back(f);
  }
  return list;
}

std::string file(const std::string& name) {
  std::ifstream in(kDir + name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string fnv1a64(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 0x100000001b3ull;
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::string be32(std::uint32_t v) {
  return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data));
}

std::string storedZlib(const std::string& data, std::size_t blockSize) {
  std::string z = "\x78\x01";
  std::size_t pos = 0;
  do {
    std::size_t n = std::min(blockSize, data.size() - pos);
    bool last = pos + n == data.size();
    z += char(last ? 1 : 0);
    z += {char(n & 0xff), char(n >> 8), char(~n & 0xff), char((~n >> 8) & 0xff)};
    z += data.substr(pos, n);
    pos += n;
  } while (pos < data.size());
  return z + be32(adler32(data));
}

std::string ihdr(std::uint32_t width, std::uint32_t height, int depth, int colour, int interlace) {
  return be32(width) + be32(height) + std::string{char(depth), char(colour), 0, 0, char(interlace)};
}

std::string rgbaPng(int width, int height, const std::vector<std::uint8_t>& rgba) {
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw += '\0';
    raw.append(reinterpret_cast<const char*>(rgba.data()) + std::size_t(y) * width * 4, std::size_t(width) * 4);
  }
  return kSignature + chunk("IHDR", ihdr(std::uint32_t(width), std::uint32_t(height), 8, 6)) +
         chunk("IDAT", storedZlib(raw)) + chunk("IEND", "");
}

}  // namespace ink::png_test
