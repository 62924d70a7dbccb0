// 2.5D models: models, parts, channels, the channel sliders, extremes and the drawing order.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindModels(StudioClass& c) {
  c.function("models", +[](const Page& p) { return toJs(p.studio.models()); })
      .function("modelInfo", +[](const Page& p, std::string id) { return toJs(p.studio.modelInfo(id)); })
      .function("createModel", +[](Page& p, std::string name, bool fromSelection) {
        return toJs(p.studio.createModel(name, fromSelection));
      })
      .function("renameModel", +[](Page& p, std::string id, std::string name) { return toJs(p.studio.renameModel(id, name)); })
      .function("deleteModel", +[](Page& p, std::string id) { return toJs(p.studio.deleteModel(id)); })
      .function("addPart", +[](Page& p, std::string model, std::string name) { return toJs(p.studio.addPart(model, name)); })
      .function("renamePart", +[](Page& p, std::string model, std::string part, std::string name) {
        return toJs(p.studio.renamePart(model, part, name));
      })
      .function("deletePart", +[](Page& p, std::string model, std::string part) {
        return toJs(p.studio.deletePart(model, part));
      })
      .function("assignSelectionToPart", +[](Page& p, std::string part) { return toJs(p.studio.assignSelectionToPart(part)); })
      .function("setCurrentPart", +[](Page& p, std::string part) { p.studio.setCurrentPart(part); })
      .function("currentPart", +[](const Page& p) { return p.studio.currentPart(); })
      .function("addChannel", +[](Page& p, std::string model, std::string name, double lo, double hi, double def) {
        return toJs(p.studio.addChannel(model, name, lo, hi, def));
      })
      .function("removeChannel", +[](Page& p, std::string model, std::string channel) {
        return toJs(p.studio.removeChannel(model, channel));
      })
      .function("renameChannel", +[](Page& p, std::string model, std::string channel, std::string name) {
        return toJs(p.studio.renameChannel(model, channel, name));
      })
      .function("setModelBlend", +[](Page& p, std::string model, std::string blend) {
        return toJs(p.studio.setModelBlend(model, blend));
      })
      .function("selectModel", +[](Page& p, std::string id) { return toJs(p.studio.selectModel(id)); })
      .function("selectedModel", +[](const Page& p) { return p.studio.selectedModel(); })
      .function("setChannel", +[](Page& p, std::string channel, double v) { return toJs(p.studio.setChannel(channel, v)); })
      .function("sliders", +[](const Page& p) { return toJs(p.studio.sliders()); })
      .function("createExtreme", +[](Page& p) { return toJs(p.studio.createExtreme()); })
      .function("editExtreme", +[](Page& p, std::string id) { return toJs(p.studio.editExtreme(id)); })
      .function("deleteExtreme", +[](Page& p, std::string id) { return toJs(p.studio.deleteExtreme(id)); })
      .function("sortingOrder", +[](const Page& p) { return toJs(p.studio.sortingOrder()); })
      .function("moveCurve", +[](Page& p, std::string curve, double at) { return toJs(p.studio.moveCurve(curve, at)); })
      .function("movePart", +[](Page& p, std::string part, double at) { return toJs(p.studio.movePart(part, at)); })
      .function("setCurveVisible", +[](Page& p, std::string curve, bool on) {
        return toJs(p.studio.setCurveVisible(curve, on));
      });
}

}  // namespace ink
