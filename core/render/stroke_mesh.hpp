#pragma once
// Tessellation of one stroke's outline: a variable-width strip along the flattened centre line,
// round caps, round joins at corners; the fragment shader anti-aliases its edges.
#include <vector>

#include "core/render/flatten.hpp"
#include "core/render/mesh_writer.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

/// Chord tolerance of flattening, in device px at the zoom tessellated for.
inline constexpr double kFlattenToleranceDevicePx = 0.3;
/// A turn sharper than this between two chords is a corner (round join); gentler turns share
/// one mitred cross-section, so translucent ink never doubles up along smooth curves.
inline constexpr double kCornerTurnDeg = 35.0;

struct TessellationScale {
  double devicePxPerScenePx = 1.0;  // zoom * devicePixelRatio
  double toleranceDevicePx = kFlattenToleranceDevicePx;
  double toleranceScene() const { return toleranceDevicePx / devicePxPerScenePx; }
};

/// Appends the outline of `path` in `colour` (straight sRGB; each point's alpha multiplies it).
/// Each cross-section is two rim vertices at the true outline (centre +- normal * width/2),
/// pushed out by half a device px through their extrusion, where the shader's coverage ramp
/// ends (InkVertex). Hairlines (< 1 device px wide) become 1 device px wide with their coverage
/// as alpha. A single point (or a path that never moves) is a round dot.
/// `closed` strokes whose ends meet are joined at the seam instead of capped.
/// `scratch` is reused between calls to avoid allocation.
void appendStrokeOutline(const StrokePath& path, bool closed, const Rgba& colour, const TessellationScale& scale,
                         MeshWriter& out, std::vector<FlatPoint>& scratch);
/// The same from the path already flattened at `scale.toleranceScene()` (flattenPath): a filled
/// stroke's fill and outline share one flattening. A loop's repeated end point is dropped from `pts`.
void appendFlatOutline(std::vector<FlatPoint>& pts, bool closed, const Rgba& colour,
                       const TessellationScale& scale, MeshWriter& out);

}  // namespace ink
