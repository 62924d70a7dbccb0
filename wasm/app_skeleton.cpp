// App: the level 2 calls of the page (a model's rest skeleton, bindings and order overrides;
// posing instances at the current frame; what the camera view shows of a rigged instance). The
// Editor checks and makes every edit; this adapts names and numbers from the page and refuses
// what the page cannot mean (NaN, fractional counts, unknown names), with nothing changed.
#include <cmath>

#include "core/anim/scene_at_frame.hpp"
#include "wasm/app.hpp"

namespace ink {
namespace {

bool finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

const Instance* findInstance(const Scene& s, const std::string& id) {
  for (const Instance& i : s.instances) {
    if (i.id == id) return &i;
  }
  return nullptr;
}

const char* kNotNumbers = "the angles and lengths need finite numbers";

}  // namespace

const Skeleton* App::skeleton(const std::string& modelId) const {
  const DocumentModel* m = model(modelId);
  return m ? &m->skeleton : nullptr;
}

const std::string& App::selectedBone() const { return editor_.selectedBone(); }
void App::selectBone(const std::string& boneId) { editor_.selectBone(boneId); }

std::string App::addBone(const std::string& modelId, const std::string& parentId, double hx, double hy, double tx,
                         double ty, const std::string& name) {
  if (!finite({hx, hy, tx, ty})) { refuse("a bone's head and tail need finite numbers"); return {}; }
  auto r = editor_.addBone(modelId, parentId, {hx, hy}, {tx, ty}, name);
  return done(r) ? r.value() : std::string();
}

bool App::renameBone(const std::string& modelId, const std::string& boneId, const std::string& name) {
  return done(editor_.renameBone(modelId, boneId, name));
}
bool App::deleteBone(const std::string& modelId, const std::string& boneId) {
  return done(editor_.deleteBone(modelId, boneId));
}
bool App::setBoneParent(const std::string& modelId, const std::string& boneId, const std::string& parentId) {
  return done(editor_.setBoneParent(modelId, boneId, parentId));
}

bool App::setBoneRest(const std::string& modelId, const std::string& boneId, double length, double yaw,
                      double pitch, double roll) {
  if (!finite({length, yaw, pitch, roll})) return refuse(kNotNumbers);
  return done(editor_.setBoneRest(modelId, boneId, length, BoneAngles{yaw, pitch, roll}));
}

bool App::setBoneLimits(const std::string& modelId, const std::string& boneId, const JointLimits& l) {
  if (!finite({l.minYaw, l.maxYaw, l.minPitch, l.maxPitch, l.minRoll, l.maxRoll}))
    return refuse("joint limits need finite numbers");
  return done(editor_.setBoneLimits(modelId, boneId, l));
}

bool App::bindPart(const std::string& modelId, const std::string& partId, const std::string& boneId) {
  if (partId.empty()) return refuse("bind which part? the part id is empty");
  return done(editor_.bindToBone(modelId, partId, {}, boneId));
}

bool App::bindCurve(const std::string& modelId, const std::string& curveId, const std::string& boneId) {
  if (curveId.empty()) return refuse("bind which curve? the curve id is empty");
  return done(editor_.bindToBone(modelId, {}, curveId, boneId));
}

bool App::setBindingWeights(const std::string& modelId, const std::string& partId, const std::string& curveId,
                            const std::string& secondBoneId, const std::vector<double>& flat) {
  if (flat.size() % 3 != 0) return refuse("weights come in threes: at, first, second");
  std::vector<WeightKnot> knots;
  for (std::size_t i = 0; i < flat.size(); i += 3) {
    if (!finite({flat[i], flat[i + 1], flat[i + 2]})) return refuse("weights need finite numbers");
    knots.push_back({flat[i], flat[i + 1], flat[i + 2]});
  }
  return done(editor_.setBindingWeights(modelId, partId, curveId, secondBoneId, std::move(knots)));
}

bool App::unbind(const std::string& modelId, const std::string& partId, const std::string& curveId) {
  return done(editor_.unbind(modelId, partId, curveId));
}

std::string App::addOrderOverride(const std::string& modelId, const std::string& kind, const std::string& extremeId,
                                  const std::string& frontPart, const std::string& backPart,
                                  const std::string& rangeChannel, double from, double to) {
  OrderOverride o;
  if (kind == "extremeOrder") o.kind = OrderOverrideKind::ExtremeOrder;
  else if (kind == "inFront") o.kind = OrderOverrideKind::InFront;
  else { refuse("the override is 'extremeOrder' or 'inFront', not '" + kind + "'"); return {}; }
  if (!finite({from, to})) { refuse("the override's range needs finite numbers"); return {}; }
  o.extremeId = extremeId;
  o.frontPart = frontPart;
  o.backPart = backPart;
  o.rangeChannel = rangeChannel;
  o.from = from;
  o.to = to;
  auto r = editor_.addOrderOverride(modelId, std::move(o));
  return done(r) ? r.value() : std::string();
}

bool App::removeOrderOverride(const std::string& modelId, const std::string& overrideId) {
  return done(editor_.removeOrderOverride(modelId, overrideId));
}

void App::setShowWeights(bool on) { editor_.setShowWeights(on); }
bool App::showWeights() const { return editor_.showWeights(); }

bool App::setPoseInstance(const std::string& instanceId) {
  if (!instanceId.empty() && !findInstance(editor_.document().scene, instanceId))
    return refuse("no instance " + instanceId);
  poseInstance_ = instanceId;
  lastError_.clear();
  syncPoseContext();
  return true;
}

std::string App::poseInstance() const {
  const Scene& scene = editor_.document().scene;
  if (!poseInstance_.empty() && findInstance(scene, poseInstance_)) return poseInstance_;
  for (const Instance& i : scene.instances) {
    const DocumentModel* m = model(i.modelId);
    if (m && !m->skeleton.empty()) return i.id;
  }
  return {};
}

void App::syncPoseContext() {
  const std::string instance = cameraView_ ? poseInstance() : std::string();
  std::string now = instance + '@' + std::to_string(frame_);
  if (now == poseContext_) return;
  poseContext_ = std::move(now);
  editor_.setPoseContext(instance, frame_);
}

std::optional<BoneAngles> App::bonePose(const std::string& instanceId, const std::string& boneId) const {
  return editor_.bonePoseAt(instanceId, boneId, frame_);
}

bool App::poseBone(const std::string& instanceId, const std::string& boneId, double yaw, double pitch, double roll) {
  if (!finite({yaw, pitch, roll})) return refuse("a pose needs finite angles");
  return done(editor_.poseBone(instanceId, boneId, BoneAngles{yaw, pitch, roll}, frame_));
}

bool App::reachFor(const std::string& instanceId, const std::string& endBoneId, double chainLength, double x,
                   double y) {
  if (!finite({x, y})) return refuse("the target needs finite numbers");
  if (!(chainLength >= 1 && chainLength <= 1000 && chainLength == std::floor(chainLength)))
    return refuse("the chain length is a whole number of bones, at least 1");
  return done(editor_.reachFor(instanceId, endBoneId, std::size_t(chainLength), {x, y}, frame_));
}

bool App::flipBend(const std::string& instanceId, const std::string& endBoneId) {
  return done(editor_.flipBend(instanceId, endBoneId, frame_));
}

bool App::setIkChainLength(double bones) {
  if (!(bones >= 1 && bones <= double(kMaxIkChainLength) && bones == std::floor(bones)))
    return refuse("the chain length is a whole number of bones, 1 to " + std::to_string(kMaxIkChainLength));
  editor_.setIkChainLength(std::size_t(bones));
  lastError_.clear();
  return true;
}

int App::ikChainLength() const { return int(editor_.ikChainLength()); }

std::vector<BonePose> App::copyPose(const std::string& instanceId) const { return editor_.poseAt(instanceId, frame_); }

bool App::pastePose(const std::string& instanceId, const std::vector<BonePose>& pose) {
  for (const BonePose& p : pose) {
    if (!finite({p.yaw, p.pitch, p.roll})) return refuse("a pose needs finite angles (bone " + p.boneId + ")");
  }
  return done(editor_.pastePose(instanceId, pose, frame_));
}

std::string App::createPartExtreme(const std::string& instanceId, const std::string& partId) {
  auto r = editor_.createPartExtreme(instanceId, partId, frame_);
  if (r) cameraView_ = false;  // the new extreme is the drawing edited; sync selects its model
  return done(r) ? r.value() : std::string();
}

FrameEvaluator& App::animationEvaluator() {
  if (!evaluatorReady_ || evaluatorRevision_ != editor_.documentRevision()) {
    evaluator_.setModels(editor_.document().models);
    evaluatorRevision_ = editor_.documentRevision();
    evaluatorReady_ = true;
  }
  return evaluator_;
}

std::optional<std::vector<std::string>> App::partOrder(const std::string& instanceId) {
  const Document& doc = editor_.document();
  if (!findInstance(doc.scene, instanceId)) { refuse("no instance " + instanceId); return std::nullopt; }
  lastError_.clear();
  for (const EvaluatedInstance& p : animationEvaluator().evaluate(doc.scene, doc.timeline, frame_).instances) {
    if (p.instanceId == instanceId) return p.partOrder;
  }
  return std::vector<std::string>{};
}

std::optional<std::vector<ScreenBone>> App::screenBones(const std::string& instanceId) {
  const Document& doc = editor_.document();
  const Instance* in = findInstance(doc.scene, instanceId);
  if (!in) { refuse("no instance " + instanceId); return std::nullopt; }
  lastError_.clear();
  const DocumentModel* m = model(in->modelId);
  if (!m || m->skeleton.empty()) return std::vector<ScreenBone>{};
  if (rigModel_ != m->id || rigRevision_ != editor_.documentRevision()) {
    rig_.build(*m, m->skeleton);
    rigModel_ = m->id;
    rigRevision_ = editor_.documentRevision();
  }
  const Scene animated = sceneAtFrame(doc.scene, doc.timeline, frame_);
  const Instance* posed = findInstance(animated, instanceId);
  return posed ? rig_.screenBones(*posed, animated.camera) : std::vector<ScreenBone>{};
}

bool App::moveBoneKey(const std::string& instanceId, const std::string& boneId, double from, double to) {
  if (!finite({from, to})) return refuse("a key's frames need finite numbers");
  return done(editor_.moveBoneKey(instanceId, boneId, from, to));
}

bool App::deleteBoneKey(const std::string& instanceId, const std::string& boneId, double frame) {
  return done(editor_.deleteBoneKey(instanceId, boneId, frame));
}

bool App::setBoneKeyInterpolation(const std::string& instanceId, const std::string& boneId, double frame,
                                  KeyInterpolation interpolation, double tension, double continuity, double bias) {
  return done(editor_.setBoneKeyInterpolation(instanceId, boneId, frame, interpolation, tension, continuity, bias));
}

const std::vector<std::string>& App::selectedIds() const { return editor_.selection(); }

bool App::bindCurves(const std::string& modelId, const std::vector<std::string>& curveIds, const std::string& boneId) {
  return done(editor_.bindCurvesToBone(modelId, curveIds, boneId));
}

}  // namespace ink
