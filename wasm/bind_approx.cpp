// Approximate 3D models (docs/approximate-3d.md, "In the studio"): the pen's 3D mode, the object
// and paint primitive chosen, what the 3D section shows of a model and its edits. Transforms
// cross as an array of nine numbers.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::fromJs;
using js::toJs;

void bindApprox(StudioClass& c) {
  c.function("setApproxMode", +[](Page& p, std::string mode) { return toJs(p.studio.setApproxMode(mode)); })
      .function("selectApproxObject", +[](Page& p, std::string id) { return toJs(p.studio.selectApproxObject(id)); })
      .function("setPaintPrimitive", +[](Page& p, std::string id) { return toJs(p.studio.setPaintPrimitive(id)); })
      .function("setShowSilhouettes", +[](Page& p, bool on) { p.studio.setShowSilhouettes(on); })
      .function("approxInfo", +[](const Page& p, std::string model) { return toJs(p.studio.approxInfo(model)); })
      .function("setApproxObjectName", +[](Page& p, std::string id, std::string name) {
        return toJs(p.studio.setApproxObjectName(id, name));
      })
      .function("setApproxObjectShape", +[](Page& p, std::string id, std::string shape) {
        return toJs(p.studio.setApproxObjectShape(id, shape));
      })
      .function("setApproxObjectDepth", +[](Page& p, std::string id, double depth) {
        return toJs(p.studio.setApproxObjectDepth(id, depth));
      })
      .function("setApproxTransform", +[](Page& p, std::string id, val nine) {
        Result<std::vector<double>> v = fromJs<std::vector<double>>(nine, "the transform");
        return toJs(v ? p.studio.setApproxTransform(id, v.value()) : Result<>(v.refusal()));
      })
      .function("deleteApproxObject", +[](Page& p, std::string id) { return toJs(p.studio.deleteApproxObject(id)); })
      .function("copySilhouettes", +[](Page& p) { return toJs(p.studio.copySilhouettes()); })
      .function("newExtremeFromPose", +[](Page& p) { return toJs(p.studio.newExtremeFromPose()); })
      .function("deletePaintStroke", +[](Page& p, std::string id) { return toJs(p.studio.deletePaintStroke(id)); });
}

}  // namespace ink
