#pragma once
// Small faces for the face tests: a head outline outside every part, a mouth with two emotion
// channels (smile, frown) and eyes with one (squint), drawn at yaw 0 and yaw 90.
#include "core/model/model.hpp"

namespace ink::test {

/// Channel indices of face(): yaw 0, pitch 1, smile 2, frown 3, squint 4.
inline constexpr std::size_t kSmile = 2, kFrown = 3, kSquint = 4;

/// A one-segment curve from (x, y) whose inner points are lifted by `lift`, `width` wide.
Stroke faceLine(const std::string& id, double x, double y, double lift, float width = 2);

/// Neutral extremes at yaw 0 and 90; smile, frown and squint at 100 % at both yaws. Curves: the
/// outline "h1" (no part), the mouth "m1", the eye "y1". `drawn40`: a smile at 40 % at yaw 0 too.
Model face(bool drawn40 = false);

/// The extreme of face() at (yaw, smile, frown, squint).
const Extreme& extremeAt(const Model& m, double yaw, double smile, double frown, double squint);
const Stroke& curveOf(const std::vector<Stroke>& drawing, const std::string& id);

}  // namespace ink::test
