#pragma once
// Numbers as the exported files write them: fixed decimals, trailing zeros dropped, never
// "-0", never the locale's separator, so the same drawing always gives the same bytes.
#include <string>

namespace ink {

/// Coordinates in output px: 2 decimals (a hundredth of a pixel).
inline constexpr int kCoordinateDecimals = 2;
/// Scale factors, colour channels and opacities: 4 decimals.
inline constexpr int kFactorDecimals = 4;

/// Appends `value` rounded to `decimals` after the point ("12.5", "3", "-0.25"); a value that
/// is not finite is written as 0 (the files have no way to say NaN).
void appendNumber(std::string& out, double value, int decimals = kCoordinateDecimals);

}  // namespace ink
