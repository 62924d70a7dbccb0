#pragma once
// A brush tip's coverage as a PNG in one colour, for an SVG <image>: the tip's own PNG shows
// its own colours, but a tip paints only through its coverage in the stroke's colour
// (core/render/brush_tips.hpp), so the exported image is made from that coverage.
#include <cstdint>
#include <span>
#include <string>

#include "core/stroke/stroke_style.hpp"

namespace ink {

/// An indexed PNG of width x height px: palette entry i is `colour` (its rgb, straight sRGB)
/// at alpha i, and pixel k takes entry coverage[k] (rows top to bottom). Stored (uncompressed)
/// deflate blocks: about one byte a pixel, written without a compressor.
std::string coveragePng(int width, int height, std::span<const std::uint8_t> coverage, const Rgba& colour);

}  // namespace ink
