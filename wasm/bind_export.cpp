// The camera's output and what leaves the studio: output frames drawn on the output canvas, the
// SVG of a frame and the Lottie of the animation in slices.
#include "wasm/bind.hpp"

namespace ink {

using js::toJs;

void bindExport(StudioClass& c) {
  c.function("setOutput", +[](Page& p, double w, double h, std::string background, bool safeArea) {
     return toJs(p.studio.setOutput(w, h, background, safeArea));
   })
      .function("fitCameraFrame", +[](Page& p) { p.studio.fitCameraFrame(); })
      // Draws frame `frame` at the output size on the canvas `selector` (made on the first call).
      .function("renderOutput", +[](Page& p, std::string selector, double frame) {
        return toJs(p.renderOutput(selector, frame));
      })
      .function("svgOfFrame", +[](Page& p, double frame) { return toJs(p.studio.svgOfFrame(frame)); })
      .function("beginLottie", +[](Page& p) { return toJs(p.studio.beginLottie()); })
      .function("addLottieFrames", +[](Page& p, int count) { return toJs(p.studio.addLottieFrames(count)); })
      .function("finishLottie", +[](Page& p) { return toJs(p.studio.finishLottie()); })
      .function("cancelLottie", +[](Page& p) { p.studio.cancelLottie(); });
}

}  // namespace ink
