#pragma once
// The names of a model's enums as the file, the UI and messages spell them: one table each.
#include <optional>
#include <string_view>

#include "core/model/channel.hpp"
#include "core/model/model.hpp"

namespace ink {

std::string_view toName(ChannelKind k);  // "yaw", "pitch", "custom"
std::optional<ChannelKind> channelKindFromName(std::string_view name);

std::string_view toName(BlendMode b);  // "linear", "smooth"
std::optional<BlendMode> blendModeFromName(std::string_view name);

}  // namespace ink
