// embind adapters of the level 2 calls (wasm/app_skeleton.cpp): skeletons, bindings, order
// overrides and posing, as the bone and pose panels call them. Values cross as plain JS objects;
// a value of the wrong type from the page is refused like every other bad input.
#include "wasm/bindings_skeleton.hpp"

#include <emscripten/val.h>

#include "core/anim/key_names.hpp"
#include "core/rig/bone_rotation.hpp"

using emscripten::val;

namespace ink {
namespace {

val numbers(std::initializer_list<double> v) {
  val a = val::array();
  for (double x : v) a.call<void>("push", x);
  return a;
}

val angles(const BoneAngles& a) {
  val o = val::object();
  o.set("yaw", a.yaw);
  o.set("pitch", a.pitch);
  o.set("roll", a.roll);
  return o;
}

val limits(const JointLimits& l) {
  val o = val::object();
  o.set("on", l.on);
  o.set("minYaw", l.minYaw);
  o.set("maxYaw", l.maxYaw);
  o.set("minPitch", l.minPitch);
  o.set("maxPitch", l.maxPitch);
  o.set("minRoll", l.minRoll);
  o.set("maxRoll", l.maxRoll);
  return o;
}

val bones(const Skeleton& s) {
  val list = val::array();
  for (const Bone& b : s.bones) {
    val x = val::object();
    x.set("id", b.id);
    x.set("name", b.name);
    x.set("parentId", b.parentId);
    x.set("length", b.length);
    x.set("head", numbers({b.head.x, b.head.y, b.head.z}));
    x.set("rest", angles(anglesFromRotation(b.rest)));
    x.set("limits", limits(b.limits));
    list.call<void>("push", x);
  }
  return list;
}

val bindings(const Skeleton& s) {
  val list = val::array();
  for (const BoneBinding& b : s.bindings) {
    val x = val::object();
    x.set("partId", b.partId);
    x.set("curveId", b.curveId);
    x.set("boneId", b.boneId);
    x.set("secondBoneId", b.secondBoneId);
    val weights = val::array();
    for (const WeightKnot& k : b.weights) weights.call<void>("push", numbers({k.at, k.first, k.second}));
    x.set("weights", weights);
    list.call<void>("push", x);
  }
  return list;
}

val overrides(const Skeleton& s) {
  val list = val::array();
  for (const OrderOverride& o : s.overrides) {
    val x = val::object();
    x.set("id", o.id);
    x.set("kind", std::string(o.kind == OrderOverrideKind::ExtremeOrder ? "extremeOrder" : "inFront"));
    x.set("extremeId", o.extremeId);
    x.set("frontPart", o.frontPart);
    x.set("backPart", o.backPart);
    x.set("rangeChannel", o.rangeChannel);
    x.set("from", o.from);
    x.set("to", o.to);
    list.call<void>("push", x);
  }
  return list;
}

val skeleton(const App& a, const std::string& modelId) {
  const Skeleton* s = a.skeleton(modelId);
  if (!s) return val::null();
  val o = val::object();
  o.set("bones", bones(*s));
  o.set("bindings", bindings(*s));
  o.set("overrides", overrides(*s));
  return o;
}

val bonePose(const App& a, const std::string& instanceId, const std::string& boneId) {
  std::optional<BoneAngles> p = a.bonePose(instanceId, boneId);
  return p ? angles(*p) : val::null();
}

val copyPose(const App& a, const std::string& instanceId) {
  val list = val::array();
  for (const BonePose& p : a.copyPose(instanceId)) {
    val x = angles(BoneAngles{p.yaw, p.pitch, p.roll});
    x.set("boneId", p.boneId);
    list.call<void>("push", x);
  }
  return list;
}

bool pastePose(App& a, const std::string& instanceId, const val& pose) {
  if (!pose.isArray()) return a.refuse("a pose is a list of {boneId, yaw, pitch, roll}");
  std::vector<BonePose> bones;
  const int n = pose["length"].as<int>();
  for (int i = 0; i < n; ++i) {
    const val p = pose[i];
    if (p.isNull() || p.isUndefined() || !p["boneId"].isString() || !p["yaw"].isNumber() ||
        !p["pitch"].isNumber() || !p["roll"].isNumber())
      return a.refuse("pose entry " + std::to_string(i) + " is not {boneId, yaw, pitch, roll}");
    bones.push_back({p["boneId"].as<std::string>(), p["yaw"].as<double>(), p["pitch"].as<double>(),
                     p["roll"].as<double>()});
  }
  return a.pastePose(instanceId, bones);
}

bool setBindingWeights(App& a, const std::string& modelId, const std::string& partId, const std::string& curveId,
                       const std::string& secondBoneId, const val& flat) {
  if (!flat.isArray()) return a.refuse("weights are a flat list: at, first, second per knot");
  std::vector<double> v;
  const int n = flat["length"].as<int>();
  for (int i = 0; i < n; ++i) {
    if (!flat[i].isNumber()) return a.refuse("weights are numbers");
    v.push_back(flat[i].as<double>());
  }
  return a.setBindingWeights(modelId, partId, curveId, secondBoneId, v);
}

bool setBoneLimits(App& a, const std::string& modelId, const std::string& boneId, bool on, double minYaw,
                   double maxYaw, double minPitch, double maxPitch, double minRoll, double maxRoll) {
  return a.setBoneLimits(modelId, boneId, JointLimits{on, minYaw, maxYaw, minPitch, maxPitch, minRoll, maxRoll});
}

val partOrder(App& a, const std::string& instanceId) {
  std::optional<std::vector<std::string>> order = a.partOrder(instanceId);
  if (!order) return val::null();
  val list = val::array();
  for (const std::string& id : *order) list.call<void>("push", id);
  return list;
}

val screenBones(App& a, const std::string& instanceId) {
  std::optional<std::vector<ScreenBone>> b = a.screenBones(instanceId);
  if (!b) return val::null();
  val list = val::array();
  for (const ScreenBone& s : *b) {
    val x = val::object();
    x.set("boneId", s.boneId);
    x.set("head", numbers({s.head.x, s.head.y}));
    x.set("tail", numbers({s.tail.x, s.tail.y}));
    x.set("depth", s.depth);
    x.set("inFront", s.inFront);
    list.call<void>("push", x);
  }
  return list;
}

bool setBoneKeyInterpolation(App& a, const std::string& instanceId, const std::string& boneId, double frame,
                             const std::string& interpolation, double tension, double continuity, double bias) {
  std::optional<KeyInterpolation> kind = keyInterpolationFromName(interpolation);
  if (!kind) return a.refuse("the interpolation is 'hold', 'linear', 'ease' or 'tcb', not '" + interpolation + "'");
  return a.setBoneKeyInterpolation(instanceId, boneId, frame, *kind, tension, continuity, bias);
}

val selectedIds(const App& a) {
  val list = val::array();
  for (const std::string& id : a.selectedIds()) list.call<void>("push", id);
  return list;
}

bool bindCurves(App& a, const std::string& modelId, const val& curveIds, const std::string& boneId) {
  if (!curveIds.isArray()) return a.refuse("curves to bind are a list of curve ids");
  std::vector<std::string> ids;
  const int n = curveIds["length"].as<int>();
  for (int i = 0; i < n; ++i) {
    if (!curveIds[i].isString()) return a.refuse("curve ids are strings");
    ids.push_back(curveIds[i].as<std::string>());
  }
  return a.bindCurves(modelId, ids, boneId);
}

}  // namespace

void bindSkeleton(const emscripten::class_<App>& app) {
  app.function("skeleton", &skeleton)
      .function("selectedBone", +[](const App& a) { return a.selectedBone(); })
      .function("selectBone", &App::selectBone)
      .function("addBone", &App::addBone)
      .function("renameBone", &App::renameBone)
      .function("deleteBone", &App::deleteBone)
      .function("setBoneParent", &App::setBoneParent)
      .function("setBoneRest", &App::setBoneRest)
      .function("setBoneLimits", &setBoneLimits)
      .function("bindPart", &App::bindPart)
      .function("bindCurve", &App::bindCurve)
      .function("setBindingWeights", &setBindingWeights)
      .function("unbind", &App::unbind)
      .function("addOrderOverride", &App::addOrderOverride)
      .function("removeOrderOverride", &App::removeOrderOverride)
      .function("setShowWeights", &App::setShowWeights)
      .function("showWeights", &App::showWeights)
      .function("setPoseInstance", &App::setPoseInstance)
      .function("poseInstance", &App::poseInstance)
      .function("bonePose", &bonePose)
      .function("poseBone", &App::poseBone)
      .function("reachFor", &App::reachFor)
      .function("flipBend", &App::flipBend)
      .function("setIkChainLength", &App::setIkChainLength)
      .function("ikChainLength", &App::ikChainLength)
      .function("copyPose", &copyPose)
      .function("pastePose", &pastePose)
      .function("createPartExtreme", &App::createPartExtreme)
      .function("partOrder", &partOrder)
      .function("screenBones", &screenBones)
      .function("moveBoneKey", &App::moveBoneKey)
      .function("deleteBoneKey", &App::deleteBoneKey)
      .function("setBoneKeyInterpolation", &setBoneKeyInterpolation)
      .function("selectedIds", &selectedIds)
      .function("bindCurves", &bindCurves);
}

}  // namespace ink
