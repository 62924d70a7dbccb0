#pragma once
// The paper in the mode "All extremes" (docs/approximate-3d.md, "All extremes side by side"):
// every extreme of the selected model in its tile, drawn from the document, laid out again only
// when the document, the model or the canvas changed; and the pen's stroke routed to the tile it
// started in. Kept by the studio (studio_extreme_tiles.cpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/base/fields.hpp"
#include "core/studio/approx_extreme_view.hpp"
#include "core/render/drawing_view.hpp"
#include "core/render/overlay.hpp"
#include "core/studio/extreme_tiles.hpp"

namespace ink {

/// One tile as the page sees it, canvas CSS px: its box, and where a model point of its extreme
/// is (canvas = origin + scale * model, on an unturned paper).
struct ExtremeTileInfo {
  std::string extremeId;
  double left = 0, top = 0, right = 0, bottom = 0;
  double scale = 1, originX = 0, originY = 0;
  static constexpr auto fields() {
    return std::tuple{field("extremeId", &ExtremeTileInfo::extremeId), field("left", &ExtremeTileInfo::left),
                      field("top", &ExtremeTileInfo::top), field("right", &ExtremeTileInfo::right),
                      field("bottom", &ExtremeTileInfo::bottom), field("scale", &ExtremeTileInfo::scale),
                      field("originX", &ExtremeTileInfo::originX), field("originY", &ExtremeTileInfo::originY)};
  }
};

struct TilesShown {
  bool on = false;
  ExtremeTiles tiles;
  std::vector<Stroke> drawing;  // every tile's frame and drawing, placed
  DrawingView view;
  std::string key;              // what the drawing was made from (model, revision, canvas)
  std::uint64_t revision = std::uint64_t(1) << 61;  // view revisions apart from the paper's
  /// The tile the pen's current stroke started in (it stays in that tile's map to the end).
  std::optional<std::size_t> strokeTile;
  std::vector<double> records;  // scratch: a batch mapped into the extremes' model px
  Stroke live;                  // the stroke being drawn, placed into its tile
  Overlay overlay;              // none: the editor's overlay is in one extreme's model px
  ApproxExtremeView approx;     // each tile's paint and guides (apart from the paper's own)

  /// Off and forgotten; the revisions go on counting (a render cache must never meet an old
  /// revision number with a new drawing).
  void reset() {
    const std::uint64_t r = revision;
    *this = TilesShown{};
    revision = r;
  }
};

}  // namespace ink
