#include "core/brush/png_pixels.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace ink {

namespace {

/// One pass of the image: all of it, or one of Adam7's seven (PNG spec 8.2).
struct Pass {
  std::uint32_t x0, y0, dx, dy;
};
constexpr Pass kWhole[1] = {{0, 0, 1, 1}};
constexpr Pass kAdam7[7] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                            {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};

std::uint32_t span(std::uint32_t size, std::uint32_t start, std::uint32_t step) {
  return size > start ? (size - start + step - 1) / step : 0;
}

std::size_t rowBytes(const PngHeader& h, std::uint32_t width) {
  return (std::size_t(width) * std::size_t(h.channels() * h.bitDepth) + 7) / 8;
}

template <typename F>
void forEachPass(const PngHeader& h, F&& f) {
  const Pass* passes = h.interlaced ? kAdam7 : kWhole;
  int n = h.interlaced ? 7 : 1;
  for (int i = 0; i < n; ++i) {
    std::uint32_t w = span(h.width, passes[i].x0, passes[i].dx), rows = span(h.height, passes[i].y0, passes[i].dy);
    if (w > 0 && rows > 0) f(passes[i], w, rows);
  }
}

std::uint8_t paeth(int a, int b, int c) {
  int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);  // |p-a|, |p-b|, |p-c|
  return std::uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

/// Reverses the filter of one row in place (PNG spec 9.2); `prior` is the unfiltered row above
/// (zeros for the first row of a pass).
bool unfilter(int type, std::uint8_t* row, const std::uint8_t* prior, std::size_t n, std::size_t bpp) {
  switch (type) {
    case 0: return true;
    case 1: for (std::size_t i = bpp; i < n; ++i) row[i] = std::uint8_t(row[i] + row[i - bpp]); return true;
    case 2: for (std::size_t i = 0; i < n; ++i) row[i] = std::uint8_t(row[i] + prior[i]); return true;
    case 3:
      for (std::size_t i = 0; i < n && i < bpp; ++i) row[i] = std::uint8_t(row[i] + prior[i] / 2);
      for (std::size_t i = bpp; i < n; ++i) row[i] = std::uint8_t(row[i] + (row[i - bpp] + prior[i]) / 2);
      return true;
    case 4:
      // Left and upper-left are 0 in the first pixel, where Paeth picks the byte above.
      for (std::size_t i = 0; i < n && i < bpp; ++i) row[i] = std::uint8_t(row[i] + prior[i]);
      for (std::size_t i = bpp; i < n; ++i) row[i] = std::uint8_t(row[i] + paeth(row[i - bpp], prior[i], prior[i - bpp]));
      return true;
    default: return false;
  }
}

/// Reads sample `i` of a row at `depth` bits.
unsigned sample(const std::uint8_t* row, std::size_t i, int depth) {
  if (depth == 8) return row[i];
  if (depth == 16) return unsigned(row[2 * i]) << 8 | row[2 * i + 1];
  std::size_t bit = i * std::size_t(depth);
  return (row[bit / 8] >> (8 - depth - int(bit % 8))) & ((1u << depth) - 1);
}

/// A sample at `depth` bits as 8 bits, rounded to nearest.
std::uint8_t to8(unsigned v, int depth) {
  if (depth == 8) return std::uint8_t(v);
  if (depth == 16) return std::uint8_t((v * 255u + 32767u) / 65535u);
  return std::uint8_t(v * 255u / ((1u << depth) - 1));
}

/// Converts one unfiltered row of `w` pixels to RGBA8 at `out`, `step` pixels apart.
bool convertRow(const PngParts& parts, const std::uint8_t* row, std::uint32_t w, std::uint8_t* out, std::size_t step) {
  const PngHeader& h = parts.header;
  const int d = h.bitDepth;
  const std::size_t stride = step * 4;
  if (h.colour == PngColour::Rgba && d == 8 && step == 1) {
    std::memcpy(out, row, std::size_t(w) * 4);
    return true;
  }
  for (std::uint32_t x = 0; x < w; ++x, out += stride) {
    switch (h.colour) {
      case PngColour::Grey: {
        unsigned v = sample(row, x, d);
        out[0] = out[1] = out[2] = to8(v, d);
        out[3] = parts.hasKey && v == parts.key[0] ? 0 : 255;
        break;
      }
      case PngColour::Rgb: {
        unsigned r = sample(row, 3 * std::size_t(x), d), g = sample(row, 3 * std::size_t(x) + 1, d),
                 b = sample(row, 3 * std::size_t(x) + 2, d);
        out[0] = to8(r, d), out[1] = to8(g, d), out[2] = to8(b, d);
        out[3] = parts.hasKey && r == parts.key[0] && g == parts.key[1] && b == parts.key[2] ? 0 : 255;
        break;
      }
      case PngColour::Palette: {
        unsigned i = sample(row, x, d);
        if (i >= parts.palette.size()) return false;
        std::memcpy(out, parts.palette[i].data(), 4);
        break;
      }
      case PngColour::GreyAlpha:
        out[0] = out[1] = out[2] = to8(sample(row, 2 * std::size_t(x), d), d);
        out[3] = to8(sample(row, 2 * std::size_t(x) + 1, d), d);
        break;
      case PngColour::Rgba:
        for (std::size_t c = 0; c < 4; ++c) out[c] = to8(sample(row, 4 * std::size_t(x) + c, d), d);
        break;
    }
  }
  return true;
}

}  // namespace

std::size_t pngDataSize(const PngHeader& h) {
  std::size_t n = 0;
  forEachPass(h, [&](const Pass&, std::uint32_t w, std::uint32_t rows) { n += std::size_t(rows) * (1 + rowBytes(h, w)); });
  return n;
}

std::string pngPixels(const PngParts& parts, std::vector<std::uint8_t>& data, std::vector<std::uint8_t>& rgba) {
  const PngHeader& h = parts.header;
  const std::size_t bpp = std::max<std::size_t>(1, std::size_t(h.channels() * h.bitDepth) / 8);
  rgba.assign(std::size_t(h.width) * h.height * 4, 0);
  std::vector<std::uint8_t> zeros(rowBytes(h, h.width) + 1, 0);
  std::size_t pos = 0;
  std::string error;
  forEachPass(h, [&](const Pass& p, std::uint32_t w, std::uint32_t rows) {
    const std::size_t n = rowBytes(h, w);
    const std::uint8_t* prior = zeros.data();
    for (std::uint32_t r = 0; r < rows && error.empty(); ++r, pos += 1 + n) {
      std::uint8_t* row = data.data() + pos + 1;
      if (!unfilter(data[pos], row, prior, n, bpp)) {
        error = "corrupt PNG: unknown filter type " + std::to_string(data[pos]);
        return;
      }
      std::size_t y = p.y0 + std::size_t(r) * p.dy;
      std::uint8_t* out = rgba.data() + (y * h.width + p.x0) * 4;
      if (!convertRow(parts, row, w, out, p.dx)) error = "corrupt PNG: a pixel's palette index is past the end of PLTE";
      prior = row;
    }
  });
  return error;
}

}  // namespace ink
