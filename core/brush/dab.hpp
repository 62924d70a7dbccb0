#pragma once
// Dabs: the stamps of a paint or air brush, placed along the fitted curve by arc length at
// exact sub-pixel positions. Computed from the curve every frame, so an in-betweened or
// deformed stroke's paint follows it continuously.
#include <cstdint>
#include <vector>

#include "core/stroke/stroke.hpp"

namespace ink {

struct Dab {
  float x = 0, y = 0;    // centre, scene px (not rounded)
  float radius = 0;      // scene px
  float opacity = 0;     // 0..1: colour alpha x pressure opacity x fade-in of a newly appearing dab,
                         // with an airbrush's flow laid on (1 - (1 - opacity) (1 - a)^flow)
  float angle = 0;       // radians: rotation of the tip (random per dab, or the pen's azimuth)
  float stretch = 1;     // the tip's length along `angle` over its width (the pen's altitude)
  bool operator==(const Dab&) const = default;
};

/// Whether the stroke's dabs are drawn swept (each joined to the next, the continuous limit
/// of stamping: no banding, no scalloped edges): a paint brush with the round tip.
inline bool sweptDabs(const BrushStyle& b) { return b.kind == BrushKind::Paint && b.tipId.empty(); }

/// Appends the dabs of `stroke` (a Paint or Air brush stroke; nothing for Solid) to `out`:
/// dabs along the curve every `spacing` x local diameter of arc length. An airbrush's `flow`
/// is laid onto those dabs as extra paint (each tick interval's dab spread over the dabs it
/// spans). The dab set changes continuously with the curve: a dab that appears as the curve
/// lengthens fades in (swept dabs need not: the sweep reaches it already), jitter comes from
/// (seed, dab index), never from positions; with tilt on, each dab's tip takes the pen's lean
/// at its place (Stroke::lean). A stroke with `paintDabs` (paint on an approximate 3D object)
/// paints exactly those instead, whatever its path: each as it is (stretch 1), ones that are
/// not finite, of no size or (unless drawn swept) of no opacity left out.
void appendDabs(const Stroke& stroke, std::vector<Dab>& out);

/// The `flow` ticks of an airbrush stroke from its samples (Stroke::flow): where the pen was
/// along the way it travelled, every 1 / flowRate s from the stroke's start, moving or not.
/// Ascending; at most dab::kMaxFlowDabs + 1 (dab_limits.hpp). Empty unless an Air stroke
/// that lasted at least one tick.
std::vector<float> flowFromSamples(const Stroke& stroke);
/// The same for samples kept apart from the stroke (the pen tool's live stroke), with `style`
/// holding the pressure curve the path was fitted with.
std::vector<float> flowFromSamples(const std::vector<Sample>& samples, const StrokePath& path,
                                   const StrokeStyle& style);

}  // namespace ink
