#pragma once
// Which brush painted a stroke and how its tip behaves. The stroke stays a fitted curve: the
// brush only decides how that curve is painted (core/brush turns it into dabs every frame).
#include <cstdint>
#include <string>

namespace ink {

enum class BrushKind : int {
  Solid = 0,  // the variable-width line (tessellated outline, core/render)
  Paint = 1,  // dabs into a mask blended by max: one stroke never covers more than its opacity
  Air = 2,    // dabs accumulate (half-float target); paint also flows with time, moving or resting
};

/// The range of each brush setting: what the file holds (core/io/file_quantities.hpp) and what
/// the App accepts, so a brush the animator can set always saves and loads as set.
struct BrushRange {
  double lo, hi;  // inclusive
};
inline constexpr BrushRange kSoftnessRange{0, 1};
inline constexpr BrushRange kSpacingRange{0.005, 10};  // fraction of the diameter (200 dabs a diameter at most)
inline constexpr BrushRange kFlowRateRange{0, 1000};   // dabs per second held still
inline constexpr BrushRange kJitterRange{0, 1};        // fraction of the radius
inline constexpr BrushRange kTiltStretchRange{0, 1};   // 0: tilt never stretches the tip, 1: as a leaning nib

/// Diameter and opacity come from the stroke's PressureCurve and colour exactly as for the
/// solid line (diameter = width(pressure), opacity = colour.a * opacity(pressure)).
struct BrushStyle {
  BrushKind kind = BrushKind::Solid;
  float softness = 0.0f;     // 0: hard round tip, 1: soft to its centre (falloff across the radius)
  float spacing = 0.25f;     // distance between dabs as a fraction of the local diameter
  float flowRate = 20.0f;    // airbrush: dabs per second of drawing time, moving or held still
  float jitter = 0.0f;       // random offset of each dab, as a fraction of its radius
  std::uint32_t seed = 0;    // per stroke, stable: the same dab always gets the same jitter
  std::string tipId;         // "" = round tip; else the id of a BrushTip in Document::tips
  // The pen's tilt (Stroke::lean, core/stroke/pen_lean.hpp), off by default (format 6):
  bool tiltTurns = false;    // the tip turns to the pen's azimuth (a textured tip's image turns)
  float tiltStretch = 0.0f;  // 0..1: the tip lengthens along the lean as the pen lies down
  bool operator==(const BrushStyle&) const = default;
};

}  // namespace ink
