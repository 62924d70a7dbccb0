#pragma once
// Which of a model's channels are facial emotion channels (dissertation 6.3.1) and whom they
// concern: a part with emotion channels of its own is blended over the whole model's channels
// and its own emotion channels only, from the extremes where every other emotion channel is
// neutral. Curves outside every such part ignore the emotion channels altogether.
#include <cstddef>
#include <string>
#include <vector>

#include "core/model/model.hpp"

namespace ink {

/// The degree an emotion channel is neutral at, and the one its extreme version is drawn at.
inline constexpr double kNeutralDegree = 0, kFullDegree = 100;

/// Indices of the model's emotion channels that list `partId`, in channel order.
std::vector<std::size_t> emotionChannelsOf(const Model& model, const std::string& partId);

/// The parts some emotion channel lists, in the model's part order (ids; unknown ids skipped).
std::vector<std::string> partsWithEmotions(const Model& model);

/// Whether extreme `e` shows the curves of `partId` (or, for an empty id, the curves outside
/// every part with emotions) as they are drawn: every emotion channel that does not list the
/// part is at its neutral degree there. A "smile" version of the mouth says nothing about the
/// eyes.
bool extremeShowsPart(const Model& model, const Extreme& e, const std::string& partId);

}  // namespace ink
