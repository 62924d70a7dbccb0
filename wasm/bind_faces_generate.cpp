// Faces: expressions generated for new viewpoints (docs/faces.md). generateExpressions(model,
// method) with method "robust" or "ratio" returns {ok, value: {made, replaced, keptEdited,
// keptDrawn, problems, message}} or {ok: false, error}.
#include "wasm/bind.hpp"

namespace ink {

using js::toJs;

void bindFacesGenerate(StudioClass& c) {
  c.function("generateExpressions", +[](Page& p, std::string model, std::string method) {
    return toJs(p.studio.generateExpressions(model, method));
  });
}

}  // namespace ink
