#pragma once
// Channels of a model: add, rename, remove (planned as steps on a model that stays unchanged).
#include "core/commands/edit_plan.hpp"

namespace ink {

/// A custom channel `id` with a range and default; every extreme gets the default on it.
StepsPlan planAddChannel(const DocumentModel& m, std::string id, std::string name, double min, double max,
                      double defaultValue);
StepsPlan planRenameChannel(const DocumentModel& m, const std::string& channelId, std::string name);
/// Refused for yaw and pitch, and while extremes differ along the channel (they would collapse
/// onto each other): move them to one value first.
StepsPlan planRemoveChannel(const DocumentModel& m, const std::string& channelId);

}  // namespace ink
