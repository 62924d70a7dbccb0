#pragma once
// The pen's lean: which way the pen leans over the paper and how far, from the tilt the
// digitiser reports, kept along the stroke (Stroke::lean) so a tip can turn and stretch with
// it (BrushStyle::tiltTurns, tiltStretch), in in-betweens too.
#include <vector>

#include "core/geom/vec2.hpp"
#include "core/stroke/brush_style.hpp"
#include "core/stroke/sample.hpp"

namespace ink {

/// Knots of a lean track: one every this many scene px of the pen's way, at most kMaxLeanKnots.
inline constexpr double kLeanKnotSpacing = 8.0;
inline constexpr std::size_t kMaxLeanKnots = 256;

/// The part of the pen's unit direction (tip to top) that lies in the paper, from Pointer
/// Events tiltX / tiltY in degrees (-90..90; W3C Pointer Events Level 3, section "tiltX" /
/// "tiltY" and "Converting between tiltX/tiltY and altitudeAngle/azimuthAngle": tan(tiltX) =
/// x / z and tan(tiltY) = y / z of the pen's direction, so the azimuth is
/// atan2(tan tiltY, tan tiltX) and the altitude atan(1 / hypot(tan tiltX, tan tiltY))). Its
/// direction is the azimuth, its length cos(altitude): 0 upright, 1 lying flat. Computed as
/// (sin tx cos ty, cos tx sin ty, cos tx cos ty), which stays finite at 90 degrees.
Vec2 leanOfTilt(double tiltXDegrees, double tiltYDegrees);

/// The lean track of a stroke drawn with `samples` (Stroke::lean): knots evenly spaced along
/// the pen's way, each the hat-weighted mean of the samples' leans around it. Empty when no
/// sample leans (a mouse, an upright pen) or a value is not finite.
std::vector<float> leanFromSamples(const std::vector<Sample>& samples);

/// The pen's tilt as Pointer Events report it (degrees) for a lean: the inverse of leanOfTilt.
void tiltOfLean(Vec2 lean, float& tiltX, float& tiltY);

/// A lean turned with the drawing by the linear map [a b; c d] (a rotated or mirrored
/// selection): its direction mapped, its length (the altitude) kept.
Vec2 turnedLean(Vec2 lean, double a, double b, double c, double d);

/// The lean at `fraction` (0..1) of the arc: linear between knots; (0, 0) for an empty or
/// malformed track.
Vec2 leanAt(const std::vector<float>& track, double fraction);

/// `track` resampled to `knots` evenly spaced knots (for blending in-betweens); zeros if empty.
std::vector<float> resampledLean(const std::vector<float>& track, std::size_t knots);

/// How a tip lies for a pen leaning `lean`: turned to the azimuth (radians, scene axes) and
/// stretched along it by 1 + tiltStretch x (1 / sin(altitude) - 1), at most 4x: the footprint
/// of a round nib pressed at that altitude.
struct TipPose {
  float angle = 0;
  float stretch = 1;
};
TipPose tipPose(Vec2 lean, const BrushStyle& brush);
/// Whether the brush uses the lean at all.
inline bool usesTilt(const BrushStyle& b) { return b.tiltTurns || b.tiltStretch > 0; }

}  // namespace ink
