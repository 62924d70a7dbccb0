#pragma once
// A frame as the vector files hold it, shared by the SVG and Lottie writers: per visible stroke,
// back to front, its fill (with the holes the renderer cuts), its outline polygons and a brush
// stroke's dabs, all in output px.
#include <optional>
#include <vector>

#include "core/brush/dab.hpp"
#include "core/export/output_framing.hpp"
#include "core/export/stroke_outline.hpp"
#include "core/render/drawing_view.hpp"

namespace ink {

/// Rings filled in one colour (output px).
struct VectorShape {
  std::vector<Ring> rings;
  bool evenOdd = false;  // a fill with its holes; outlines fill nonzero
  Rgba colour;           // straight sRGB; colour.a is the whole opacity (path alphas included)
};

/// A paint or air brush stroke's dabs (centres and radii in output px).
struct VectorDabs {
  BrushKind kind = BrushKind::Paint;
  Rgba colour;                      // the stroke's rgb; each dab carries its opacity
  float softness = 0;
  const BrushTip* tip = nullptr;    // a textured tip of the drawing's, or nullptr for the round tip
  std::vector<Dab> dabs;
};

struct VectorStroke {
  std::optional<VectorShape> fill;     // drawn first
  std::optional<VectorShape> outline;  // a solid stroke's line
  std::optional<VectorDabs> dabs;      // a brush stroke's line
  bool empty() const { return !fill && !outline && !dabs; }
};

/// The visible strokes of `drawing` that draw anything, back to front (hidden strokes are left
/// out whatever drawing.hiddenOpacity says: a file shows the picture, not the editor's hints).
std::vector<VectorStroke> vectorPicture(const DrawingView& drawing, const OutputFraming& framing);

}  // namespace ink
