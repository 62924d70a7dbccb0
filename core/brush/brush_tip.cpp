#include "core/brush/brush_tip.hpp"

#include <cmath>
#include <cstdio>

#include "core/brush/png_decode.hpp"

namespace ink {

namespace {
/// Bytes as MiB with two decimals, rounded up (so a file just over the limit never reads as it).
std::string mib(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", std::ceil(double(bytes) * 100.0 / double(1u << 20)) / 100.0);
  std::string s = text;
  return s.ends_with(".00") ? s.substr(0, s.size() - 3) : s;
}
}  // namespace

Result<BrushTip> makeTip(std::string id, std::string name, std::string png) {
  // The file limit comes first: nothing of a too-large file is looked at.
  if (png.size() > kMaxTipFileBytes)
    return refuse("a brush tip file can be at most " + mib(kMaxTipFileBytes) + " MiB (this one is " + mib(png.size()) +
                  " MiB)");
  if (!png.empty() && png.size() < 8 && std::string("\x89PNG\r\n\x1a\n").starts_with(png))
    return refuse("truncated PNG: it ends inside the signature");
  Result<PngImage> decoded = decodePng(png, std::uint32_t(kMaxTipSide));
  if (!decoded) return decoded.refusal();
  PngImage& image = decoded.value();
  return BrushTip{std::move(id), std::move(name), std::move(png), image.width, image.height, std::move(image.rgba)};
}

}  // namespace ink
