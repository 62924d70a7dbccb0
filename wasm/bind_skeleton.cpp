// Level 2: a model's skeleton, bindings and order overrides; posing instances at the current frame.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::fromJs;
using js::toJs;

void bindSkeleton(StudioClass& c) {
  c.function("skeleton", +[](const Page& p, std::string model) { return toJs(p.studio.skeleton(model)); })
      .function("selectedBone", +[](const Page& p) { return p.studio.selectedBone(); })
      .function("selectBone", +[](Page& p, std::string id) { p.studio.selectBone(id); })
      .function("addBone", +[](Page& p, std::string model, std::string parent, double hx, double hy, double tx, double ty,
                               std::string name) { return toJs(p.studio.addBone(model, parent, hx, hy, tx, ty, name)); })
      .function("renameBone", +[](Page& p, std::string model, std::string bone, std::string name) {
        return toJs(p.studio.renameBone(model, bone, name));
      })
      .function("deleteBone", +[](Page& p, std::string model, std::string bone) {
        return toJs(p.studio.deleteBone(model, bone));
      })
      .function("setBoneParent", +[](Page& p, std::string model, std::string bone, std::string parent) {
        return toJs(p.studio.setBoneParent(model, bone, parent));
      })
      .function("setBoneRest", +[](Page& p, std::string model, std::string bone, double length, double yaw,
                                   double pitch, double roll) {
        return toJs(p.studio.setBoneRest(model, bone, length, yaw, pitch, roll));
      })
      // {on, minYaw, maxYaw, minPitch, maxPitch, minRoll, maxRoll}
      .function("setBoneLimits", +[](Page& p, std::string model, std::string bone, val limits) {
        Result<JointLimits> l = fromJs<JointLimits>(limits, "the joint limits");
        return toJs(l ? p.studio.setBoneLimits(model, bone, l.value()) : Result<>(l.refusal()));
      })
      .function("bindPart", +[](Page& p, std::string model, std::string part, std::string bone) {
        return toJs(p.studio.bindPart(model, part, bone));
      })
      .function("bindCurve", +[](Page& p, std::string model, std::string curve, std::string bone) {
        return toJs(p.studio.bindCurve(model, curve, bone));
      })
      .function("bindCurves", +[](Page& p, std::string model, val curves, std::string bone) {
        Result<std::vector<std::string>> ids = fromJs<std::vector<std::string>>(curves, "the curves to bind");
        return toJs(ids ? p.studio.bindCurves(model, ids.value(), bone) : Result<>(ids.refusal()));
      })
      // Weights as a flat list: at, first, second per knot.
      .function("setBindingWeights", +[](Page& p, std::string model, std::string part, std::string curve,
                                         std::string second, val flat) {
        Result<std::vector<double>> w = fromJs<std::vector<double>>(flat, "the weights");
        return toJs(w ? p.studio.setBindingWeights(model, part, curve, second, w.value()) : Result<>(w.refusal()));
      })
      .function("unbind", +[](Page& p, std::string model, std::string part, std::string curve) {
        return toJs(p.studio.unbind(model, part, curve));
      })
      .function("addOrderOverride", +[](Page& p, std::string model, std::string kind, std::string extreme,
                                        std::string front, std::string back, std::string channel, double from,
                                        double to) {
        return toJs(p.studio.addOrderOverride(model, kind, extreme, front, back, channel, from, to));
      })
      .function("removeOrderOverride", +[](Page& p, std::string model, std::string id) {
        return toJs(p.studio.removeOrderOverride(model, id));
      })
      .function("setShowWeights", +[](Page& p, bool on) { p.studio.setShowWeights(on); })
      .function("showWeights", +[](const Page& p) { return p.studio.showWeights(); })
      .function("setPoseInstance", +[](Page& p, std::string id) { return toJs(p.studio.setPoseInstance(id)); })
      .function("poseInstance", +[](const Page& p) { return p.studio.poseInstance(); })
      .function("bonePose", +[](const Page& p, std::string instance, std::string bone) {
        return toJs(p.studio.bonePose(instance, bone));
      })
      .function("poseBone", +[](Page& p, std::string instance, std::string bone, double yaw, double pitch, double roll) {
        return toJs(p.studio.poseBone(instance, bone, yaw, pitch, roll));
      })
      .function("reachFor", +[](Page& p, std::string instance, std::string bone, double chain, double x, double y) {
        return toJs(p.studio.reachFor(instance, bone, chain, x, y));
      })
      .function("flipBend", +[](Page& p, std::string instance, std::string bone) {
        return toJs(p.studio.flipBend(instance, bone));
      })
      .function("setIkChainLength", +[](Page& p, double n) { return toJs(p.studio.setIkChainLength(n)); })
      .function("ikChainLength", +[](const Page& p) { return int(p.studio.ikChainLength()); })
      .function("copyPose", +[](const Page& p, std::string instance) { return toJs(p.studio.copyPose(instance)); })
      // [{boneId, yaw, pitch, roll}]
      .function("pastePose", +[](Page& p, std::string instance, val pose) {
        Result<std::vector<BonePose>> bones = fromJs<std::vector<BonePose>>(pose, "the pose");
        return toJs(bones ? p.studio.pastePose(instance, bones.value()) : Result<>(bones.refusal()));
      })
      .function("createPartExtreme", +[](Page& p, std::string instance, std::string part) {
        return toJs(p.studio.createPartExtreme(instance, part));
      })
      .function("partOrder", +[](Page& p, std::string instance) { return toJs(p.studio.partOrder(instance)); })
      .function("screenBones", +[](Page& p, std::string instance) { return toJs(p.studio.screenBones(instance)); })
      .function("moveBoneKey", +[](Page& p, std::string instance, std::string bone, double from, double to) {
        return toJs(p.studio.moveBoneKey(instance, bone, from, to));
      })
      .function("deleteBoneKey", +[](Page& p, std::string instance, std::string bone, double frame) {
        return toJs(p.studio.deleteBoneKey(instance, bone, frame));
      })
      .function("setBoneKeyInterpolation", +[](Page& p, std::string instance, std::string bone, double frame,
                                               std::string interpolation, double tension, double continuity,
                                               double bias) {
        return toJs(p.studio.setBoneKeyInterpolation(instance, bone, frame, interpolation, tension, continuity, bias));
      });
}

}  // namespace ink
