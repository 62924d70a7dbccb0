#pragma once
// All extremes of the edited model side by side in one picture (dissertation 5.3.3: "displaying
// (and working on) all extreme frames in a multi-window approach", where a stroke painted in one
// is at once reflected in the others). Pure: the layout of the tiles over the paper, each
// extreme's drawing placed into its tile, and the map back from a point of the picture to the
// tile's extreme and the model point under it. The studio (studio_extreme_tiles.cpp) feeds it
// the drawings and routes the pen.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/geom/box.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// One extreme's tile: where it sits in the picture (scene px of the paper) and how its drawing
/// (model px) is placed there: picture = offset + scale * model.
struct ExtremeTile {
  std::string extremeId;
  Box frame;
  double scale = 1;
  Vec2 offset{0, 0};

  Vec2 toPicture(Vec2 model) const { return offset + scale * model; }
  Vec2 toModel(Vec2 picture) const { return (picture - offset) / scale; }
};

struct ExtremeTiles {
  std::vector<ExtremeTile> tiles;  // row by row, in the order the extremes were given
  int columns = 0, rows = 0;
};

/// Lays one tile per extreme over `picture` in the grid (columns x rows) that shows the drawings
/// largest, `gap` px between tiles and round the edge. Every drawing gets the same scale, the
/// one that fits `content` (the union of the extremes' drawings, model px) into a tile, centred
/// in it, so the extremes compare at one size. Empty when there is no extreme or the picture or
/// gap is no usable size; an empty `content` is taken as the picture itself.
ExtremeTiles layoutExtremeTiles(std::span<const std::string> extremeIds, const Box& content, const Box& picture,
                                double gap);

/// The box of a drawing's visible strokes: control points grown by half their widths, paint
/// dabs by their radii (model px).
Box drawingBounds(std::span<const Stroke> drawing);

/// Appends `drawing` placed into `tile` to `out`: control points, widths and paint dabs moved
/// and scaled, raw samples dropped, each id suffixed "@<extreme id>" (the same curve is in
/// every tile).
void placeInTile(std::span<const Stroke> drawing, const ExtremeTile& tile, std::vector<Stroke>& out);

/// The tile's thin frame, a closed stroke round it (drawn under its drawing).
Stroke tileFrame(const ExtremeTile& tile);

/// The tile under a picture point and the model point there; none between tiles or outside.
struct TileHit {
  std::size_t tile = 0;
  Vec2 model{0, 0};
};
std::optional<TileHit> tileAt(const ExtremeTiles& tiles, Vec2 picture);

}  // namespace ink
