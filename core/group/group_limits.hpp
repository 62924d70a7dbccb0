#pragma once
// A group's joint limits applied to its angle, in one place for turning by keys (forward
// kinematics), for the keys themselves and for turns found by inverse kinematics.
#include <string>

#include "core/group/point_group.hpp"

namespace ink {

/// The angle within the limits: an angle with an equivalent a whole turn away inside the range
/// becomes that equivalent (a range of 90..270 holds -160 as 200), any other is clamped to the
/// range's nearer end. A non-finite angle counts as 0 (no turn). Unchanged when the limits are off.
double limitedAngle(const GroupLimits& limits, double degrees);

/// Why these limits cannot be a group's ("" when they can): min or max not a number, min above
/// max, or beyond +-kMaxGroupLimitDegrees.
std::string groupLimitsProblem(const GroupLimits& limits);

}  // namespace ink
