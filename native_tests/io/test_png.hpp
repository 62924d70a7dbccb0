#pragma once
// PNG files for the brush-tip tests, written from scratch (RGBA8, unfiltered rows, zlib stored
// blocks): small, valid, and easy to break on purpose.
#include <cstdint>
#include <string>
#include <vector>

namespace ink::test {

/// A PNG of straight RGBA8 pixels, rows top to bottom (rgba.size() == width * height * 4).
std::string encodePng(int width, int height, const std::vector<std::uint8_t>& rgba);
/// A width x height PNG with a soft dot in the middle: what a brush tip looks like.
std::string dotPng(int width, int height);

}  // namespace ink::test
