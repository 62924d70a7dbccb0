#pragma once
// Channel values (ranges, defaults, extreme coordinates) live on a decimal grid: the project
// file keeps 4 decimals. Edits snap to it and every rule is checked on it, so what the editor
// accepts is exactly what a saved file gives back and the reader accepts.
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/channel.hpp"

namespace ink {

inline constexpr int kChannelDecimals = 4;           // grid step 10^-4 channel units
inline constexpr double kChannelLimit = 1e6;          // |value| at most this
inline constexpr double kChannelGridScale = 1e4;      // 10^kChannelDecimals

/// v in grid steps, clamped to +-kChannelLimit (NaN counts as 0), halves away from zero.
std::int64_t channelSteps(double v);
/// The nearest double to v's grid value (what a saved file gives back).
double snapChannelValue(double v);
/// A coordinate's grid step on channel ch: yaw taken mod 360, so 360 (and 359.99996) is 0.
std::int64_t coordinateStep(const Channel& ch, double v);
/// True when the file cannot tell the two coordinate lists apart (same steps, yaw wrapped).
bool sameChannelCoords(const std::vector<Channel>& channels, const std::vector<double>& a,
                       const std::vector<double>& b);

/// The first rule a channel's range breaks (checked on the grid): finite values within the
/// limit, yaw exactly 0..360, pitch within -90..90, min < max in grid steps, default inside.
enum class ChannelRangeProblem { None, NotFinite, Yaw, Pitch, MinNotBelowMax, DefaultOutside };
ChannelRangeProblem channelRangeProblem(const Channel& ch);
/// The problem in the animator's words ("" for None).
std::string describe(ChannelRangeProblem p, const Channel& ch);

}  // namespace ink
