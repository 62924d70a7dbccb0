#pragma once
// Facial emotion channels of a model (dissertation 6.3.1, docs/faces.md): add one for some parts
// (0..100 %, neutral default 0, every extreme at 0), and change the parts one covers.
#include <string>
#include <vector>

#include "core/commands/edit_plan.hpp"

namespace ink {

/// A custom channel `id` running 0..100 from 0 for `partIds` (existing parts, each once, at
/// least one); every extreme gets 0 on it, so each is the neutral version.
StepsPlan planAddEmotionChannel(const DocumentModel& m, std::string id, std::string name, std::vector<std::string> partIds);
/// The parts an emotion channel covers (the same rules). A custom channel of the whole model
/// becomes an emotion channel this way only if it already runs 0..100 from 0; yaw and pitch never.
StepsPlan planSetEmotionParts(const DocumentModel& m, const std::string& channelId, std::vector<std::string> partIds);

}  // namespace ink
