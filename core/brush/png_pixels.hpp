#pragma once
// The pixel layer of a PNG (PNG spec, 2nd ed., sections 7-9): scanlines with their filter
// bytes, Adam7 interlacing, and every colour type and bit depth turned into straight RGBA8.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/brush/png_chunks.hpp"

namespace ink {

/// Bytes the inflated image data of `h` holds: each (pass's) row is a filter byte and its
/// samples, rows packed to whole bytes.
std::size_t pngDataSize(const PngHeader& h);

/// Unfilters `data` (exactly pngDataSize bytes; modified in place) and writes the image as
/// straight RGBA8, rows top to bottom, into `rgba`. "" when done, else why the data is corrupt
/// (an unknown filter type, a palette index past PLTE).
std::string pngPixels(const PngParts& parts, std::vector<std::uint8_t>& data, std::vector<std::uint8_t>& rgba);

}  // namespace ink
