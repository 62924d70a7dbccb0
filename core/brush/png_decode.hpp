#pragma once
// A PNG decoder written for brush tips: any valid PNG (every colour type and bit depth,
// interlaced or not) to straight RGBA8. Bad input is refused with a message; it never reads or
// writes outside its buffers.
#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.hpp"

namespace ink {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // straight RGBA8, rows top to bottom
};

/// Decodes `bytes`; images wider or taller than `maxSide` px are refused before any pixel
/// memory is allocated. Ancillary chunks (gamma, colour profiles, text) are ignored.
Result<PngImage> decodePng(const std::string& bytes, std::uint32_t maxSide);

}  // namespace ink
