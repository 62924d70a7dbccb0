#pragma once
// The chunk layer of a PNG file (PNG spec, 2nd ed., sections 5 and 11.2): the signature, chunks
// with their CRC, IHDR, PLTE, tRNS and the concatenated IDAT data. Everything the pixels need,
// checked and gathered before any pixel memory is allocated.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace ink {

enum class PngColour : std::uint8_t { Grey = 0, Rgb = 2, Palette = 3, GreyAlpha = 4, Rgba = 6 };

struct PngHeader {
  std::uint32_t width = 0, height = 0;
  int bitDepth = 0;  // bits per sample (per palette index for Palette)
  PngColour colour = PngColour::Grey;
  bool interlaced = false;  // Adam7
  int channels() const;     // samples per pixel
};

struct PngParts {
  PngHeader header;
  std::vector<std::array<std::uint8_t, 4>> palette;  // RGBA, alpha from tRNS (else 255)
  bool hasKey = false;                 // tRNS for Grey / Rgb: the one transparent colour
  std::array<std::uint16_t, 3> key{};  // its samples at the image's bit depth (grey uses [0])
  std::vector<std::uint8_t> idat;      // the zlib stream, all IDAT chunks joined
};

/// True when `bytes` starts with the PNG signature.
bool hasPngSignature(const std::string& bytes);

/// Walks the chunks of a PNG file up to IEND. `maxSide` is checked on IHDR before anything
/// else is read. Refused for a missing signature, a truncated file, a chunk whose CRC does not
/// match, a bad or unsupported IHDR, a missing or bad PLTE, a malformed tRNS, an unknown
/// critical chunk, or no image data. Ancillary chunks other than tRNS are skipped.
Result<PngParts> readPngChunks(const std::string& bytes, std::uint32_t maxSide);

/// CRC-32 of PNG (ISO 3309 / ITU-T V.42), continuing from `crc` (0 to start).
std::uint32_t pngCrc(const std::uint8_t* p, std::size_t n, std::uint32_t crc = 0);

}  // namespace ink
