#pragma once
// The length scales the fitter looks at, derived from the tolerance: large enough that
// digitiser noise (a fraction of a px) neither makes corners nor tilts tangents, small enough
// that real features of the drawing are still seen.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/stroke/fit_settings.hpp"

namespace ink::fit {

/// Arc length (scene px) on each side of a sample over which its turn angle is measured.
inline double cornerScale(double tolerance) { return std::max(3.0, 3.0 * tolerance); }
/// Arc length (scene px) over which an end or join tangent is estimated.
inline double tangentScale(double tolerance) { return std::max(2.0, 1.5 * tolerance); }
/// At most this many samples on each side take part in a corner or tangent estimate, which
/// bounds the work per sample however dense the samples are.
inline constexpr std::size_t kWindowPoints = 16;
/// At most this many samples make one segment, which bounds the cost of refitting the tail.
inline constexpr std::size_t kMaxSegmentPoints = 512;
/// A growing tail is tried at about this many points along its length (every sample while it
/// is shorter than twice this), which bounds the refits per sample.
inline constexpr std::size_t kTriesPerTail = 16;
/// Newton reparameterisation passes per segment fit (Schneider uses 4).
inline constexpr int kReparameterisations = 4;

/// Settings the fitter can work with: tolerance within 0.01..1000 px (1 if not finite), corner
/// angle within 0..180 degrees (70 if not finite), stabiliser within 0..1 (0 if not finite).
inline FitSettings usableSettings(FitSettings s) {
  s.tolerance = std::isfinite(s.tolerance) ? std::clamp(s.tolerance, 0.01, 1000.0) : 1.0;
  s.cornerAngle = std::isfinite(s.cornerAngle) ? std::clamp(s.cornerAngle, 0.0, 180.0) : 70.0;
  s.stabiliser = std::isfinite(s.stabiliser) ? std::clamp(s.stabiliser, 0.0, 1.0) : 0.0;
  return s;
}

}  // namespace ink::fit
