// Brushes, render quality and the project's brush tips (a PNG arrives as a Uint8Array: embind
// copies it once into a std::string).
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindBrushes(StudioClass& c) {
  // {kind, softness, spacing, flowRate, jitter, tipId, tiltTurns, tiltStretch}
  c.function("setBrushStyle", +[](Page& p, val style) {
     Result<BrushStyleSetting> s = js::fromJs<BrushStyleSetting>(style, "the brush style");
     return toJs(s ? p.studio.setBrushStyle(s.value()) : Result<>(s.refusal()));
   })
      .function("getBrushStyle", +[](const Page& p) { return toJs(p.studio.brushStyle()); })
      .function("setBrushOpacity", +[](Page& p, double o) { return toJs(p.studio.setBrushOpacity(o)); })
      .function("setRenderQuality", +[](Page& p, std::string level) { return toJs(p.studio.setRenderQuality(level)); })
      .function("renderQuality", +[](const Page& p) { return p.studio.renderQuality(); })
      // x, y, radius, opacity, angle, stretch per dab of stroke i of the drawing shown, as a Float32Array.
      .function("shownDabs", +[](Page& p, int i) {
        std::vector<float> d = i < 0 ? std::vector<float>() : p.studio.shownDabs(std::size_t(i));
        return toJs(std::span<const float>(d));
      })
      // The eyedropper: {ok, value: {r, g, b, a, fill, strokeId} or null} at a canvas point (CSS px).
      .function("strokeColourAt", +[](Page& p, double x, double y) { return toJs(p.studio.strokeColourAt(x, y)); })
      .function("addBrushTip", +[](Page& p, std::string name, std::string png) {
        return toJs(p.studio.addBrushTip(name, std::move(png)));
      })
      .function("renameBrushTip", +[](Page& p, std::string id, std::string name) {
        return toJs(p.studio.renameBrushTip(id, name));
      })
      .function("removeBrushTip", +[](Page& p, std::string id) { return toJs(p.studio.removeBrushTip(id)); })
      .function("brushTips", +[](const Page& p) { return toJs(p.studio.brushTips()); })
      .function("brushTipPng", +[](const Page& p, std::string id) { return toJs(p.studio.brushTipPng(id)); });
}

}  // namespace ink
