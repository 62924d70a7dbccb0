#pragma once
// Helpers of the PNG tests: the fixtures written by native_tests/data/tips/make_tips.py, and a
// tiny PNG writer (stored deflate blocks, filter 0) for images built in the test itself.
#include <cstdint>
#include <string>
#include <vector>

namespace ink::png_test {

struct Fixture {
  std::string name;
  int width = 0, height = 0;
  std::string hash;  // FNV-1a 64 of the expected RGBA, hex
};

/// The fixtures listed in fixtures.txt.
std::vector<Fixture> fixtures();
/// A fixture file's bytes ("" if missing), e.g. file("rgb8.png").
std::string file(const std::string& name);
std::string fnv1a64(const std::vector<std::uint8_t>& bytes);

/// A PNG chunk with its length and CRC (the CRC computed independently of the decoder's).
std::string chunk(const std::string& type, const std::string& data);
/// A zlib stream of stored blocks (at most `blockSize` bytes each) holding `data`.
std::string storedZlib(const std::string& data, std::size_t blockSize = 65535);
/// A whole RGBA8 PNG of these pixels (rows top to bottom, filter 0, stored blocks).
std::string rgbaPng(int width, int height, const std::vector<std::uint8_t>& rgba);
/// The IHDR chunk's 13 bytes.
std::string ihdr(std::uint32_t width, std::uint32_t height, int depth, int colour, int interlace = 0);
std::string be32(std::uint32_t v);
inline const std::string kSignature = std::string("\x89PNG\r\n\x1a\n", 8);

}  // namespace ink::png_test
