// The studio's facial emotion channels (docs/faces.md, "Blend and mixing").
#include "core/studio/studio.hpp"

namespace ink {

Result<std::string> Studio::addEmotionChannel(const std::string& modelId, const std::string& name,
                                              const std::vector<std::string>& partIds) {
  return done(editor_.addEmotionChannel(modelId, name, partIds));
}

Result<> Studio::setEmotionChannelParts(const std::string& modelId, const std::string& channelId,
                                        const std::vector<std::string>& partIds) {
  return done(editor_.setEmotionChannelParts(modelId, channelId, partIds));
}

}  // namespace ink
