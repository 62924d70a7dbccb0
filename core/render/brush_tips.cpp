#include "core/render/brush_tips.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

std::vector<std::uint8_t> tipCoverage(const BrushTip& tip) {
  const std::size_t n = std::size_t(std::max(tip.width, 0)) * std::size_t(std::max(tip.height, 0));
  std::vector<std::uint8_t> out;
  if (n == 0 || tip.rgba.size() < n * 4) return out;
  out.resize(n);
  bool transparent = false;
  for (std::size_t i = 0; i < n && !transparent; ++i) transparent = tip.rgba[4 * i + 3] != 255;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &tip.rgba[4 * i];
    if (transparent) {
      out[i] = p[3];
    } else {
      // Rec. 709 luma weights on the stored (sRGB) values: darkness as it looks.
      double luma = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      out[i] = std::uint8_t(std::lround(255.0 - std::clamp(luma, 0.0, 255.0)));
    }
  }
  return out;
}

bool TipImages::update(std::span<const BrushTip> tips, std::vector<TipImage>& out) {
  bool changed = tips.size() != out.size();
  out.resize(tips.size());
  ids_.resize(tips.size());
  pngs_.resize(tips.size());
  for (std::size_t i = 0; i < tips.size(); ++i) {
    const BrushTip& t = tips[i];
    if (out[i].generation != 0 && ids_[i] == t.id && pngs_[i] == t.png) continue;
    ids_[i] = t.id;
    pngs_[i] = t.png;
    out[i].id = t.id;
    out[i].coverage = tipCoverage(t);
    out[i].width = out[i].coverage.empty() ? 0 : t.width;
    out[i].height = out[i].coverage.empty() ? 0 : t.height;
    out[i].generation = nextGeneration_++;
    changed = true;
  }
  return changed;
}

std::int32_t TipImages::indexOf(const std::string& id) const {
  if (id.empty()) return -1;
  for (std::size_t i = 0; i < ids_.size(); ++i)
    if (ids_[i] == id) return std::int32_t(i);
  return -1;
}

}  // namespace ink
