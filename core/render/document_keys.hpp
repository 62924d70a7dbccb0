#pragma once
// The content key of each committed stroke's render data: its own content (stroke_key.hpp),
// plus, for a fill, the closed strokes lying wholly inside it, which cut holes. Only unfilled
// closed lines cut holes (the inside of an O): a filled shape inside another is a shape of its
// own, over or under it by the drawing order, so a part behind the body stays hidden and a
// fading shape does not show the paper.
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/geom/box.hpp"
#include "core/render/stroke_mesh.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// The key of a stroke the view does not draw (a hidden curve): no render data.
inline constexpr std::uint64_t kNothingDrawn = 0x6E6F7468696E6721ull;

/// Whether `s` can cut a hole or be filled: closed, with a curve.
inline bool takesPartInFills(const Stroke& s) { return s.closed && s.path.segmentCount() > 0; }

class DocumentKeys {
 public:
  /// Keys every stroke of `strokes` (null: kNothingDrawn) and finds the holes of every fill,
  /// ring-flattened at `toleranceScene`.
  void compute(std::span<const Stroke* const> strokes, double toleranceScene);
  std::span<const std::uint64_t> keys() const { return keys_; }
  /// The holes of stroke `i` of the last compute.
  void holesOf(std::size_t i, std::vector<const Stroke*>& out) const;

 private:
  std::vector<std::uint64_t> keys_;
  // Holes of fills: (fill's index, hole) pairs sorted by fill.
  std::vector<std::pair<std::uint32_t, const Stroke*>> holes_;
  // Reused between computes.
  std::vector<std::uint32_t> closed_;
  std::vector<std::uint32_t> cutters_;  // positions in closed_ of the strokes without a fill
  std::vector<std::pair<Box, Box>> closedBounds_;  // hull of the control points, box of the anchors
  std::vector<Vec2> ring_;
  std::vector<FlatPoint> flat_;
};

}  // namespace ink
