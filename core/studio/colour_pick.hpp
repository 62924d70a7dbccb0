#pragma once
// The eyedropper's question: which colour shows at a point of the drawing on the paper, read
// from the strokes (not from pixels), so it is the colour the stroke was drawn with whatever the
// zoom, the onion skins or the render quality.
#include <cstddef>
#include <optional>
#include <string>

#include "core/base/fields.hpp"
#include "core/geom/vec2.hpp"
#include "core/render/drawing_view.hpp"

namespace ink {

struct PickedColour {
  double r = 0, g = 0, b = 0, a = 1;  // straight sRGB 0..1; `a` is the stroke's opacity
  bool fill = false;                  // the fill's colour (the point lies inside a filled closed stroke)
  std::string strokeId;
  static constexpr auto fields() {
    return std::tuple{field("r", &PickedColour::r),       field("g", &PickedColour::g),
                      field("b", &PickedColour::b),       field("a", &PickedColour::a),
                      field("fill", &PickedColour::fill), field("strokeId", &PickedColour::strokeId)};
  }
  bool operator==(const PickedColour&) const = default;
};

/// The colour at `q` (scene px) of strokes[first ..] (drawing order, back to front): walking
/// from the front, a visible stroke's line within half its width + `slack` gives its line colour;
/// a point inside the fill of a filled closed stroke (and not in a hole an unfilled closed
/// stroke cuts in it, even-odd) gives its fill colour. Hidden strokes are skipped; nothing on
/// empty paper. `toleranceScene` flattens curves for the inside test.
std::optional<PickedColour> colourAt(const StrokeRuns& strokes, std::size_t first, Vec2 q, double slack,
                                     double toleranceScene);

}  // namespace ink
