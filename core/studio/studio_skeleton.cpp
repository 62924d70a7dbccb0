// The studio's level 2 calls: a model's rest skeleton, bindings and order overrides; posing
// instances at the current frame; what the camera view shows of a rigged instance. The editor
// checks and makes every edit; the studio refuses what the page cannot mean (NaN, fractional
// counts, unknown names), with nothing changed.
#include <cmath>
#include <initializer_list>

#include "core/anim/scene_at_frame.hpp"
#include "core/studio/studio.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {
namespace {

bool finite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

const char* kNotNumbers = "the angles and lengths need finite numbers";

}  // namespace

Result<SkeletonInfo> Studio::skeleton(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  if (!m) return refuse("no model " + modelId);
  return infoOf(m->skeleton);
}

void Studio::selectBone(const std::string& boneId) {
  editor_.selectBone(boneId);
  touch();
}

Result<std::string> Studio::addBone(const std::string& modelId, const std::string& parentId, double hx, double hy,
                                    double tx, double ty, const std::string& name) {
  if (!finite({hx, hy, tx, ty})) return refuse("a bone's head and tail need finite numbers");
  return done(editor_.addBone(modelId, parentId, {hx, hy}, {tx, ty}, name));
}

Result<> Studio::renameBone(const std::string& modelId, const std::string& boneId, const std::string& name) {
  return done(editor_.renameBone(modelId, boneId, name));
}

Result<> Studio::deleteBone(const std::string& modelId, const std::string& boneId) {
  return done(editor_.deleteBone(modelId, boneId));
}

Result<> Studio::setBoneParent(const std::string& modelId, const std::string& boneId, const std::string& parentId) {
  return done(editor_.setBoneParent(modelId, boneId, parentId));
}

Result<> Studio::setBoneRest(const std::string& modelId, const std::string& boneId, double length, double yaw,
                             double pitch, double roll) {
  if (!finite({length, yaw, pitch, roll})) return refuse(kNotNumbers);
  return done(editor_.setBoneRest(modelId, boneId, length, BoneAngles{yaw, pitch, roll}));
}

Result<> Studio::setBoneLimits(const std::string& modelId, const std::string& boneId, const JointLimits& l) {
  if (!finite({l.minYaw, l.maxYaw, l.minPitch, l.maxPitch, l.minRoll, l.maxRoll}))
    return refuse("joint limits need finite numbers");
  return done(editor_.setBoneLimits(modelId, boneId, l));
}

Result<> Studio::bindPart(const std::string& modelId, const std::string& partId, const std::string& boneId) {
  if (partId.empty()) return refuse("bind which part? the part id is empty");
  return done(editor_.bindToBone(modelId, partId, {}, boneId));
}

Result<> Studio::bindCurve(const std::string& modelId, const std::string& curveId, const std::string& boneId) {
  if (curveId.empty()) return refuse("bind which curve? the curve id is empty");
  return done(editor_.bindToBone(modelId, {}, curveId, boneId));
}

Result<> Studio::bindCurves(const std::string& modelId, const std::vector<std::string>& curveIds,
                            const std::string& boneId) {
  return done(editor_.bindCurvesToBone(modelId, curveIds, boneId));
}

Result<> Studio::setBindingWeights(const std::string& modelId, const std::string& partId, const std::string& curveId,
                                   const std::string& secondBoneId, const std::vector<double>& flat) {
  if (flat.size() % 3 != 0) return refuse("weights come in threes: at, first, second");
  std::vector<WeightKnot> knots;
  for (std::size_t i = 0; i < flat.size(); i += 3) {
    if (!finite({flat[i], flat[i + 1], flat[i + 2]})) return refuse("weights need finite numbers");
    knots.push_back({flat[i], flat[i + 1], flat[i + 2]});
  }
  return done(editor_.setBindingWeights(modelId, partId, curveId, secondBoneId, std::move(knots)));
}

Result<> Studio::unbind(const std::string& modelId, const std::string& partId, const std::string& curveId) {
  return done(editor_.unbind(modelId, partId, curveId));
}

Result<std::string> Studio::addOrderOverride(const std::string& modelId, std::string_view kind,
                                             const std::string& extremeId, const std::string& frontPart,
                                             const std::string& backPart, const std::string& rangeChannel,
                                             double from, double to) {
  Result<OrderOverrideKind> k = kOrderOverrideNames.parse(kind);
  if (!k) return k.refusal();
  if (!finite({from, to})) return refuse("the override's range needs finite numbers");
  OrderOverride o;
  o.kind = k.value();
  o.extremeId = extremeId;
  o.frontPart = frontPart;
  o.backPart = backPart;
  o.rangeChannel = rangeChannel;
  o.from = from;
  o.to = to;
  return done(editor_.addOrderOverride(modelId, std::move(o)));
}

Result<> Studio::removeOrderOverride(const std::string& modelId, const std::string& overrideId) {
  return done(editor_.removeOrderOverride(modelId, overrideId));
}

void Studio::setShowWeights(bool on) {
  editor_.setShowWeights(on);
  touch();
}

Result<> Studio::setPoseInstance(const std::string& instanceId) {
  if (!instanceId.empty() && !findInstance(document().scene, instanceId)) return refuse("no instance " + instanceId);
  poseInstance_ = instanceId;
  syncPoseContext();
  touch();
  return {};
}

std::string Studio::poseInstance() const {
  const Scene& scene = document().scene;
  if (!poseInstance_.empty() && findInstance(scene, poseInstance_)) return poseInstance_;
  auto rigged = [&](const Instance* i) {
    const DocumentModel* m = i ? model(i->modelId) : nullptr;
    return m && (!m->skeleton.empty() || !m->groups.empty());
  };
  // The Pose tool poses the instance the timeline shows, else the first one with bones or
  // groups to turn.
  if (const Instance* shown = findInstance(scene, timelineInstance()); rigged(shown)) return shown->id;
  for (const Instance& i : scene.instances)
    if (rigged(&i)) return i.id;
  return {};
}

void Studio::syncPoseContext() {
  const std::string instance = playhead_.cameraView() ? poseInstance() : std::string();
  const std::string pathInstance = playhead_.cameraView() ? timelineInstance() : std::string();
  std::string now = instance + '|' + pathInstance + '@' + std::to_string(playhead_.frame());
  if (now == poseContext_) return;
  poseContext_ = std::move(now);
  editor_.setPoseContext(instance, playhead_.frame());
  editor_.setPathContext(pathInstance, playhead_.frame());
}

Result<BoneAngles> Studio::bonePose(const std::string& instanceId, const std::string& boneId) const {
  std::optional<BoneAngles> p = editor_.bonePoseAt(instanceId, boneId, currentFrame());
  if (!p) return refuse("no bone " + boneId + " on instance " + instanceId);
  return *p;
}

Result<> Studio::poseBone(const std::string& instanceId, const std::string& boneId, double yaw, double pitch,
                          double roll) {
  if (!finite({yaw, pitch, roll})) return refuse("a pose needs finite angles");
  return done(editor_.poseBone(instanceId, boneId, BoneAngles{yaw, pitch, roll}, currentFrame()));
}

Result<> Studio::reachFor(const std::string& instanceId, const std::string& endBoneId, double chainLength, double x,
                          double y) {
  if (!finite({x, y})) return refuse("the target needs finite numbers");
  if (!(chainLength >= 1 && chainLength <= 1000 && chainLength == std::floor(chainLength)))
    return refuse("the chain length is a whole number of bones, at least 1");
  return done(editor_.reachFor(instanceId, endBoneId, std::size_t(chainLength), {x, y}, currentFrame()));
}

Result<> Studio::flipBend(const std::string& instanceId, const std::string& endBoneId) {
  return done(editor_.flipBend(instanceId, endBoneId, currentFrame()));
}

Result<> Studio::setIkChainLength(double bones) {
  if (!(bones >= 1 && bones <= double(kMaxIkChainLength) && bones == std::floor(bones)))
    return refuse("the chain length is a whole number of bones, 1 to " + std::to_string(kMaxIkChainLength));
  editor_.setIkChainLength(std::size_t(bones));
  touch();
  return {};
}

std::vector<BonePose> Studio::copyPose(const std::string& instanceId) const {
  return editor_.poseAt(instanceId, currentFrame());
}

Result<> Studio::pastePose(const std::string& instanceId, const std::vector<BonePose>& pose) {
  for (const BonePose& p : pose)
    if (!finite({p.yaw, p.pitch, p.roll})) return refuse("a pose needs finite angles (bone " + p.boneId + ")");
  return done(editor_.pastePose(instanceId, pose, currentFrame()));
}

Result<std::string> Studio::createPartExtreme(const std::string& instanceId, const std::string& partId) {
  Result<std::string> r = editor_.createPartExtreme(instanceId, partId, currentFrame());
  if (r) playhead_.setCameraView(false);  // the new extreme is the drawing edited; sync selects its model
  return done(r);
}

Result<std::vector<std::string>> Studio::partOrder(const std::string& instanceId) {
  const Document& doc = document();
  if (!findInstance(doc.scene, instanceId)) return refuse("no instance " + instanceId);
  // In the camera view, the order the paper shows (with its hysteresis); else this frame's own.
  const EvaluatedFrame* f = playhead_.cameraView() ? (drawingShown(), paper_.cameraFrame()) : nullptr;
  if (!f) {
    if (!ordersReady_ || ordersRevision_ != documentRevision()) {
      orders_.setModels(doc.models);
      ordersRevision_ = documentRevision();
      ordersReady_ = true;
    }
    f = &orders_.evaluate(doc.scene, doc.timeline, currentFrame());
  }
  for (const EvaluatedInstance& p : f->instances)
    if (p.instanceId == instanceId) return p.partOrder;
  return std::vector<std::string>{};
}

Result<std::vector<ScreenBone>> Studio::screenBones(const std::string& instanceId) {
  const Document& doc = document();
  const Instance* in = findInstance(doc.scene, instanceId);
  if (!in) return refuse("no instance " + instanceId);
  const DocumentModel* m = model(in->modelId);
  if (!m || m->skeleton.empty()) return std::vector<ScreenBone>{};
  if (rigModel_ != m->id || rigRevision_ != documentRevision()) {
    rig_.build(*m, m->skeleton);
    rigModel_ = m->id;
    rigRevision_ = documentRevision();
  }
  const Scene animated = sceneAtFrame(doc.scene, doc.timeline, currentFrame());
  const Instance* posed = findInstance(animated, instanceId);
  return posed ? rig_.screenBones(*posed, animated.camera) : std::vector<ScreenBone>{};
}

Result<> Studio::moveBoneKey(const std::string& instanceId, const std::string& boneId, double from, double to) {
  if (!finite({from, to})) return refuse("a key's frames need finite numbers");
  return done(editor_.moveBoneKey(instanceId, boneId, from, to));
}

Result<> Studio::deleteBoneKey(const std::string& instanceId, const std::string& boneId, double frame) {
  return done(editor_.deleteBoneKey(instanceId, boneId, frame));
}

Result<> Studio::setBoneKeyInterpolation(const std::string& instanceId, const std::string& boneId, double frame,
                                         std::string_view interpolation, double tension, double continuity,
                                         double bias) {
  Result<KeyInterpolation> kind = keyInterpolationNamed(interpolation);
  if (!kind) return kind.refusal();
  return done(editor_.setBoneKeyInterpolation(instanceId, boneId, frame, kind.value(), tension, continuity, bias));
}

}  // namespace ink
