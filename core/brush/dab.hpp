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
  float opacity = 0;     // 0..1: colour alpha x pressure opacity x fade-in of a newly appearing dab
  float angle = 0;       // radians: rotation of a textured tip (jitter)
  bool operator==(const Dab&) const = default;
};

/// Appends the dabs of `stroke` (a Paint or Air brush stroke; nothing for Solid) to `out`:
/// dabs along the curve every `spacing` x local diameter of arc length, then the airbrush's
/// `flow` dabs. The dab set changes continuously with the curve: a dab that appears as the
/// curve lengthens fades in, jitter comes from (seed, dab index), never from positions.
void appendDabs(const Stroke& stroke, std::vector<Dab>& out);

/// The `flow` entries of an airbrush stroke from its samples: while the pen stays within a
/// spacing of where it was, paint flows at style.brush.flowRate dabs per second of held time.
/// Entries ascend; at most dab::kMaxFlowDabs (dab_limits.hpp). Empty unless an Air stroke.
std::vector<float> flowFromSamples(const Stroke& stroke);
/// The same for samples kept apart from the stroke (the pen tool's live stroke), with `style`
/// holding the pressure curve the path was fitted with.
std::vector<float> flowFromSamples(const std::vector<Sample>& samples, const StrokePath& path,
                                   const StrokeStyle& style);

}  // namespace ink
