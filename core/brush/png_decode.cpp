#include "core/brush/png_decode.hpp"

#include <string_view>

#include "core/brush/inflate.hpp"
#include "core/brush/png_chunks.hpp"
#include "core/brush/png_pixels.hpp"

namespace ink {

namespace {

/// Inflate's "truncated image data..." or "corrupt image data: why" in the PNG refusals' words
/// ("truncated PNG: image data...", "corrupt PNG: image data: why"), saying it once.
std::string inflateRefusal(const std::string& error) {
  for (std::string_view kind : {"truncated", "corrupt"})
    if (error.starts_with(kind) && error.size() > kind.size() && error[kind.size()] == ' ')
      return std::string(kind) + " PNG: " + error.substr(kind.size() + 1);
  return "corrupt PNG: " + error;
}

}  // namespace

Result<PngImage> decodePng(const std::string& bytes, std::uint32_t maxSide) {
  Result<PngParts> chunks = readPngChunks(bytes, maxSide);
  if (!chunks) return chunks.refusal();
  const PngParts& parts = chunks.value();
  std::vector<std::uint8_t> data;
  Result<> z = inflateZlib(parts.idat.data(), parts.idat.size(), pngDataSize(parts.header), data);
  if (!z) return refuse(inflateRefusal(z.error()));
  PngImage image;
  if (std::string e = pngPixels(parts, data, image.rgba); !e.empty()) return refuse(std::move(e));
  image.width = int(parts.header.width);
  image.height = int(parts.header.height);
  return image;
}

}  // namespace ink
