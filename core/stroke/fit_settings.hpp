#pragma once
// The settings that turned a stroke's samples into its curve. Saved with every stroke so that a
// later, better fitter never silently reshapes an old drawing: the curve is stored, and these
// say how it was made.
namespace ink {

/// Version of the fitting algorithm in core/stroke/; bump it when its output changes.
inline constexpr int kFitterVersion = 2;

struct FitSettings {
  double tolerance = 1.0;       // scene px: every sample lies within this of the curve
  double cornerAngle = 70.0;    // degrees of turn above which a sample becomes a corner
  double stabiliser = 0.0;      // 0 off .. 1 strongest smoothing of the pen position
  int fitterVersion = kFitterVersion;
  bool operator==(const FitSettings&) const = default;
};

}  // namespace ink
