#pragma once
// Everything one committed stroke draws, in order: its fill (with the closed strokes inside it
// cut out, even-odd) and then its outline.
#include <vector>

#include "core/render/fill_mesh.hpp"
#include "core/render/stroke_mesh.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Whether `s` draws a fill: closed, with a fill colour.
inline bool drawsFill(const Stroke& s) { return s.closed && s.style.fill.has_value(); }

/// The centre line of `s` flattened into a ring (scene px) for fills and containment tests.
void centreRing(const Stroke& s, double toleranceScene, std::vector<Vec2>& ring, std::vector<FlatPoint>& scratch);

/// Even-odd point-in-ring test.
bool insideRing(const std::vector<Vec2>& ring, Vec2 p);

/// Whether every on-curve point of `inner` lies inside `ring` (the ring of another stroke).
bool liesInside(const Stroke& inner, const std::vector<Vec2>& ring);

/// Memory appendStroke works in, kept by its caller between strokes.
struct StrokeScratch {
  std::vector<FlatPoint> flat;
  std::vector<std::vector<Vec2>> rings;  // a fill's ring, then its holes'
  FillScratch fill;
};

/// Appends the fill (when the stroke draws one; `holes` are the closed strokes wholly inside
/// it) and the outline of `s` (none for a paint or air brush stroke: its dabs draw the line).
void appendStroke(const Stroke& s, const std::vector<const Stroke*>& holes, const TessellationScale& scale,
                  MeshWriter& out, StrokeScratch& scratch);

}  // namespace ink
