// Faces, blend (docs/faces.md): facial emotion channels and the parts they cover.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::fromJs;
using js::toJs;

void bindFacesBlend(StudioClass& c) {
  c.function("addEmotionChannel", +[](Page& p, std::string model, std::string name, val parts) {
     Result<std::vector<std::string>> ids = fromJs<std::vector<std::string>>(parts, "the emotion channel's parts");
     return toJs(ids ? p.studio.addEmotionChannel(model, name, ids.value()) : Result<std::string>(ids.refusal()));
   })
      .function("setEmotionChannelParts", +[](Page& p, std::string model, std::string channel, val parts) {
        Result<std::vector<std::string>> ids = fromJs<std::vector<std::string>>(parts, "the emotion channel's parts");
        return toJs(ids ? p.studio.setEmotionChannelParts(model, channel, ids.value()) : Result<>(ids.refusal()));
      });
}

}  // namespace ink
