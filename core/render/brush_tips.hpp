#pragma once
// Textured brush tips as the GPU samples them: one coverage value per pixel, made once per tip
// revision (the frame's TipImage generation says when the backend must upload again).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/brush/brush_tip.hpp"
#include "core/render/render_data.hpp"

namespace ink {

/// How much paint each pixel of the tip lays down, 0..255, rows top to bottom. A tip with any
/// transparency paints through its alpha; a fully opaque image (a scanned or painted tip on
/// white) paints with its darkness (255 - luminance), so black is full paint and white none.
/// The tip's own colours are not used: the stroke's colour is laid through the coverage.
std::vector<std::uint8_t> tipCoverage(const BrushTip& tip);

/// Keeps a frame's TipImages in step with the tips of the drawing shown.
class TipImages {
 public:
  /// Brings `out` up to date with `tips`: a tip whose id or PNG changed gets new coverage and a
  /// new generation; others are left as they are. Returns whether anything changed.
  bool update(std::span<const BrushTip> tips, std::vector<TipImage>& out);
  /// Index in `out` of the tip with this id, -1 if none ("" is the round tip).
  std::int32_t indexOf(const std::string& id) const;

 private:
  std::vector<std::string> ids_, pngs_;
  std::uint64_t nextGeneration_ = 1;
};

}  // namespace ink
