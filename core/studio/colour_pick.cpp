#include "core/studio/colour_pick.hpp"

#include <vector>

#include "core/editor/hit_test.hpp"
#include "core/editor/stroke_extents.hpp"
#include "core/render/stroke_render.hpp"

namespace ink {

namespace {

PickedColour pickedOf(const Stroke& s, const Rgba& c, bool fill) {
  return {c.r, c.g, c.b, c.a, fill, s.id};
}

/// Whether the fill of `outer` shows at q: inside its ring an odd number of times counting the
/// holes (unfilled closed strokes lying wholly inside it), as the renderer cuts them.
bool fillShowsAt(const Stroke& outer, const StrokeRuns& strokes, Vec2 q, double tolerance) {
  std::vector<Vec2> ring, holeRing;
  std::vector<FlatPoint> scratch;
  centreRing(outer, tolerance, ring, scratch);
  if (ring.size() < 3 || !insideRing(ring, q)) return false;
  bool shows = true;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& h = strokes[i];
    if (&h == &outer || !h.visible || !h.closed || drawsFill(h) || h.path.segmentCount() == 0) continue;
    if (!liesInside(h, ring)) continue;
    centreRing(h, tolerance, holeRing, scratch);
    if (holeRing.size() >= 3 && insideRing(holeRing, q)) shows = !shows;
  }
  return shows;
}

}  // namespace

std::optional<PickedColour> colourAt(const StrokeRuns& strokes, std::size_t first, Vec2 q, double slack,
                                     double toleranceScene) {
  for (std::size_t i = strokes.size(); i-- > first;) {
    const Stroke& s = strokes[i];
    if (!s.visible || s.path.empty()) continue;
    const StrokeExtent extent = extentOf(s);
    // Its line is drawn over its own fill.
    if (lineTouches(s, extent, q, slack)) return pickedOf(s, s.style.color, false);
    if (drawsFill(s) && s.path.segmentCount() > 0 && extent.box.contains(q) &&
        fillShowsAt(s, strokes, q, toleranceScene))
      return pickedOf(s, *s.style.fill, true);
  }
  return std::nullopt;
}

}  // namespace ink
