#pragma once
// Which strokes the pointer is on: tap selection, lasso selection, the eraser's reach.
#include <optional>
#include <vector>

#include "core/doc/document.hpp"
#include "core/editor/stroke_extents.hpp"

namespace ink {

/// Whether stroke `s` is visible and its centre line passes within half its widest width
/// (`extent.maxWidth`) + `slack` of q.
bool lineTouches(const Stroke& s, const StrokeExtent& extent, Vec2 q, double slack);

/// Index of the topmost stroke whose line touches q (lineTouches).
/// `extents` are the strokes' extents, index for index (only strokes whose extent reaches q
/// are looked at closely).
std::optional<std::size_t> strokeAt(const std::vector<Stroke>& strokes,
                                    const std::vector<StrokeExtent>& extents, Vec2 q, double slack);

/// Even-odd point in polygon (the polygon is closed implicitly).
bool insidePolygon(const std::vector<Vec2>& polygon, Vec2 q);

/// Fraction (0..1) of points sampled along the stroke's curve that lie inside the polygon.
double fractionInside(const StrokePath& path, const std::vector<Vec2>& polygon);

/// Whether a stroke is touched by the eraser swept from `a` to `b` with `radius` (reach is the
/// radius plus half the stroke's width).
bool sweepTouches(const StrokePath& path, Vec2 a, Vec2 b, double radius);

}  // namespace ink
