#include "core/model/channel_values.hpp"

#include <cmath>

#include "core/base/number_text.hpp"

namespace ink {

std::int64_t channelSteps(double v) {
  if (!(v >= -kChannelLimit)) v = v != v ? 0.0 : -kChannelLimit;
  if (v > kChannelLimit) v = kChannelLimit;
  double x = v * kChannelGridScale;  // |x| <= 1e10 < 2^52, so x + 0.5 is exact
  return std::int64_t(x + (x >= 0 ? 0.5 : -0.5));
}

double snapChannelValue(double v) { return double(channelSteps(v)) / kChannelGridScale; }

std::int64_t coordinateStep(const Channel& ch, double v) {
  if (!ch.periodic()) return channelSteps(v);
  // Wrapped before snapping (any turn count), and after (359.99996 snaps to 360, which is 0).
  const std::int64_t turn = channelSteps(360.0);
  std::int64_t st = channelSteps(std::isfinite(v) ? std::fmod(v, 360.0) : v) % turn;
  return st < 0 ? st + turn : st;
}

bool sameChannelCoords(const std::vector<Channel>& channels, const std::vector<double>& a,
                       const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() != channels.size()) return false;
  for (std::size_t c = 0; c < a.size(); ++c)
    if (coordinateStep(channels[c], a[c]) != coordinateStep(channels[c], b[c])) return false;
  return true;
}

ChannelRangeProblem channelRangeProblem(const Channel& ch) {
  for (double v : {ch.min, ch.max, ch.defaultValue})
    if (!std::isfinite(v) || std::abs(v) > kChannelLimit) return ChannelRangeProblem::NotFinite;
  if (ch.kind == ChannelKind::Yaw && (ch.min != 0 || ch.max != 360)) return ChannelRangeProblem::Yaw;
  if (ch.kind == ChannelKind::Pitch && (ch.min < -90 || ch.max > 90)) return ChannelRangeProblem::Pitch;
  if (channelSteps(ch.min) >= channelSteps(ch.max)) return ChannelRangeProblem::MinNotBelowMax;
  if (ch.defaultValue < ch.min || ch.defaultValue > ch.max) return ChannelRangeProblem::DefaultOutside;
  return ChannelRangeProblem::None;
}

std::string describe(ChannelRangeProblem p, const Channel& ch) {
  const std::string range = numberText(ch.min) + ".." + numberText(ch.max);
  switch (p) {
    case ChannelRangeProblem::None: break;
    case ChannelRangeProblem::NotFinite: return "channel values must be finite and within -1000000..1000000";
    case ChannelRangeProblem::Yaw: return "the yaw channel spans 0..360 (degrees, wrapping), got " + range;
    case ChannelRangeProblem::Pitch: return "the pitch channel must lie within -90..90 degrees, got " + range;
    case ChannelRangeProblem::MinNotBelowMax:
      return "min " + numberText(ch.min) + " is not below max " + numberText(ch.max);
    case ChannelRangeProblem::DefaultOutside: return numberText(ch.defaultValue) + " is outside " + range;
  }
  return {};
}

}  // namespace ink
