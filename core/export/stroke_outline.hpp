#pragma once
// The outline of a solid stroke as polygons: the boundary of the very strip, round caps and
// round joins core/render/stroke_mesh.cpp tessellates, from the same flattening (width per
// control point, the same corner angle and mitres), so a file shows the width the paper does.
#include <vector>

#include "core/render/flatten.hpp"
#include "core/render/stroke_mesh.hpp"

namespace ink {

/// One closed polygon, scene px (implicitly closed: the last point joins the first).
using Ring = std::vector<Vec2>;

/// The rings bounding the stroke's ink, filled by the nonzero rule: one ring for an open
/// stroke (left rim forward, end cap, right rim back, start cap) or a dot, two for a closed loop
/// (its outer and inner rims, wound opposite ways). At a corner the inner rim passes through the
/// corner point, where the strip's two quads and its join meet; overlaps of the strip with
/// itself wind the same way, so nonzero fills them once. Hairlines keep their true width (an
/// SVG renderer anti-aliases them itself). Empty for an empty path.
std::vector<Ring> strokeOutline(const StrokePath& path, bool closed, const TessellationScale& scale);

/// The stroke's opacity multiplier as one number (a file fills an outline with one opacity):
/// the per-point alphas averaged along the flattened centre line, weighted by length.
float meanAlpha(const StrokePath& path, const TessellationScale& scale);

}  // namespace ink
