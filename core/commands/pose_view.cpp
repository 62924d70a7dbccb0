#include "core/commands/pose_view.hpp"

#include <cmath>

#include <glm/trigonometric.hpp>

#include "core/anim/rotation.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/commands/pose_edits.hpp"
#include "core/anim/track_property.hpp"
#include "core/rig/bone_property.hpp"
#include "core/rig/bone_rotation.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "core/rig/inverse_kinematics.hpp"
#include "core/rig/joint_limits.hpp"

namespace ink {

namespace {

constexpr double kProbeStep = 1.0;   // model px between probe points (the map is smooth at this scale)
constexpr int kNewtonSteps = 8;
constexpr double kOnTarget = 1e-6;   // scene px

/// The map model -> screen at a point, to first order: F(point + d) ~ at + (row0.d, row1.d).
struct LocalMap {
  Vec2 at{0, 0};
  glm::dvec3 row0{0}, row1{0};
};

std::optional<LocalMap> localMap(const PosedInstance& p, const glm::dvec3& point) {
  const double h = kProbeStep;
  std::vector<Vec2> s = projectModelPoints(p, {point, point + glm::dvec3{h, 0, 0}, point + glm::dvec3{0, h, 0},
                                               point + glm::dvec3{0, 0, h}});
  if (s.size() != 4) return std::nullopt;
  const Vec2 cx = (s[1] - s[0]) / h, cy = (s[2] - s[0]) / h, cz = (s[3] - s[0]) / h;
  return LocalMap{s[0], {cx.x, cy.x, cz.x}, {cx.y, cy.y, cz.y}};
}

std::vector<glm::dquat> rotationsOf(const PosedInstance& p) { return poseRotations(p.model->skeleton, p.pose); }

}  // namespace

std::optional<PosedInstance> posedInstanceAt(const Document& doc, const std::string& instanceId, double frame) {
  const DocumentModel* m = modelOfInstance(doc, instanceId);
  if (!m || !std::isfinite(frame)) return std::nullopt;
  Scene scene = sceneAtFrame(doc.scene, doc.timeline, frame);
  const Instance* in = findInstance(scene, instanceId);
  if (!in) return std::nullopt;
  PosedInstance p{m, *in, scene.camera, poseAt(doc, instanceId, frame)};
  setBonePoses(p.instance, p.pose);
  return p;
}

PosedInstance withPose(PosedInstance p, std::vector<BonePose> pose) {
  p.pose = std::move(pose);
  setBonePoses(p.instance, p.pose);
  return p;
}

std::vector<ScreenBone> screenBonesOf(const PosedInstance& p) {
  RiggedModel rig;
  rig.build(*p.model, p.model->skeleton);
  return rig.screenBones(p.instance, p.camera);
}

const std::vector<ScreenBone>* ScreenBonesCache::bonesOf(const Document& doc, std::uint64_t revision,
                                                         const std::string& instanceId, double frame) {
  if (valid_ && revision == revision_ && instanceId == instance_ && frame == frame_)
    return bones_ ? &*bones_ : nullptr;
  valid_ = true, revision_ = revision, instance_ = instanceId, frame_ = frame;
  bones_.reset();
  auto p = posedInstanceAt(doc, instanceId, frame);
  if (!p) return nullptr;
  if (!built_ || !(*p->model == model_)) {
    model_ = *p->model;
    rig_.build(model_, model_.skeleton);
    built_ = true;
  }
  bones_ = rig_.screenBones(p->instance, p->camera);
  return &*bones_;
}

std::vector<Vec2> projectModelPoints(const PosedInstance& p, const std::vector<glm::dvec3>& points) {
  // Probe bones: one root per point, at rest, in a model with the same channels.
  Model probe = makeModel(p.model->id, p.model->name);
  probe.channels = p.model->channels;
  Skeleton probeBones;
  for (std::size_t k = 0; k < points.size(); ++k) {
    Bone b;
    b.id = "b" + std::to_string(k + 1);
    b.name = b.id;
    b.head = points[k];
    b.length = kProbeStep;
    probeBones.bones.push_back(std::move(b));
  }
  Instance in = p.instance;
  eraseInstanceValues(in, kBonePropertyPrefix);
  RiggedModel rig;
  rig.build(probe, probeBones);
  std::vector<ScreenBone> bones = rig.screenBones(in, p.camera);
  std::vector<Vec2> out(points.size());
  std::size_t found = 0;
  for (const ScreenBone& b : bones) {
    std::size_t k = probeBones.boneIndex(b.boneId);
    if (k != kNoBone && b.inFront) out[k] = b.head, ++found;
  }
  if (found != points.size()) out.clear();
  return out;
}

std::optional<glm::dvec3> viewAxis(const PosedInstance& p, const glm::dvec3& point) {
  auto m = localMap(p, point);
  if (!m) return std::nullopt;
  const Orientation& o = p.instance.orientation;
  const glm::dmat3 turn = rotateY(o.yaw) * rotateX(o.pitch);
  glm::dvec3 axis = glm::normalize(glm::transpose(turn) * rotationOf(p.camera.orientation)[2]);
  // Turning u about the axis takes it towards axis x u; on screen that is clockwise (+y down)
  // when (row0 x row1) . axis > 0 (Binet-Cauchy), so flip the axis otherwise.
  const double sense = glm::dot(glm::cross(m->row0, m->row1), axis);
  if (!(std::abs(sense) > 1e-12)) return std::nullopt;
  return sense > 0 ? axis : -axis;
}

std::optional<glm::dvec3> modelPointUnder(const PosedInstance& p, const glm::dvec3& start, Vec2 target) {
  auto axis = viewAxis(p, start);
  if (!axis) return std::nullopt;
  // Two directions square to the view axis: moving along them keeps the depth.
  const glm::dvec3 helper = std::abs(axis->x) < 0.9 ? glm::dvec3{1, 0, 0} : glm::dvec3{0, 1, 0};
  const glm::dvec3 u = glm::normalize(glm::cross(*axis, helper)), v = glm::cross(*axis, u);
  glm::dvec3 at = start;
  for (int step = 0; step < kNewtonSteps; ++step) {
    auto m = localMap(p, at);
    if (!m) return std::nullopt;
    const Vec2 miss = target - m->at;
    if (glm::length(miss) < kOnTarget) break;
    const Vec2 ju{glm::dot(m->row0, u), glm::dot(m->row1, u)}, jv{glm::dot(m->row0, v), glm::dot(m->row1, v)};
    const double det = cross(ju, jv);
    if (!(std::abs(det) > 1e-18)) return std::nullopt;
    at += (cross(miss, jv) / det) * u + (cross(ju, miss) / det) * v;
  }
  return at;
}

std::optional<BonePose> turnInPicture(const PosedInstance& p, const std::string& boneId, double degrees) {
  const Skeleton& sk = p.model->skeleton;
  const std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone || !std::isfinite(degrees)) return std::nullopt;
  std::vector<BoneFrame> frames;
  boneFrames(sk, rotationsOf(p), frames);
  const BoneFrame& f = frames[i];
  auto axis = viewAxis(p, f.head);
  std::vector<Vec2> was = projectModelPoints(p, {f.head, f.tail});
  if (!axis || was.size() != 2) return std::nullopt;
  // Perspective bends the turn a little off the screen angle: correct it a few times.
  const Vec2 from = was[1] - was[0];
  double turn = degrees;
  for (int step = 0; step < kNewtonSteps; ++step) {
    const glm::dvec3 tail = f.head + glm::angleAxis(glm::radians(turn), *axis) * (f.tail - f.head);
    std::vector<Vec2> now = projectModelPoints(p, {tail});
    if (now.size() != 1) return std::nullopt;
    const Vec2 to = now[0] - was[0];
    const double seen = glm::degrees(std::atan2(cross(from, to), glm::dot(from, to)));
    double off = degrees - seen;
    off -= 360 * std::round(off / 360);
    if (std::abs(off) < 1e-9) break;
    turn += off;
  }
  const std::size_t parent = sk.bones[i].parentId.empty() ? kNoBone : sk.boneIndex(sk.bones[i].parentId);
  const glm::dquat parentWorld = parent == kNoBone ? glm::dquat{1, 0, 0, 0} : frames[parent].rotation;
  const glm::dquat world = glm::angleAxis(glm::radians(turn), *axis) * f.rotation;
  BoneAngles a = limitedAngles(sk.bones[i].limits, poseForWorldRotation(sk.bones[i], parentWorld, world));
  return BonePose{boneId, a.yaw, a.pitch, a.roll};
}

std::optional<BonePose> turnOutOfPicture(const PosedInstance& p, const std::string& boneId, double rightDegrees,
                                         double downDegrees) {
  const Skeleton& sk = p.model->skeleton;
  const std::size_t i = sk.boneIndex(boneId);
  if (i == kNoBone || !std::isfinite(rightDegrees) || !std::isfinite(downDegrees)) return std::nullopt;
  std::vector<BoneFrame> frames;
  boneFrames(sk, rotationsOf(p), frames);
  // The screen's axes are the camera's turned by the instance's roll (a turn of its picture).
  const Orientation& o = p.instance.orientation;
  const glm::dmat3 toModel = glm::transpose(rotateY(o.yaw) * rotateX(o.pitch)) * rotationOf(p.camera.orientation);
  const double r = glm::radians(o.roll), c = std::cos(r), s = std::sin(r);
  const glm::dvec3 right = toModel * glm::dvec3{c, -s, 0}, down = toModel * glm::dvec3{s, c, 0};
  // A trackball: the bone's near side follows the pointer (+z is away from the viewer).
  const glm::dquat turn = glm::angleAxis(glm::radians(downDegrees), glm::normalize(right)) *
                          glm::angleAxis(glm::radians(-rightDegrees), glm::normalize(down));
  const std::size_t parent = sk.bones[i].parentId.empty() ? kNoBone : sk.boneIndex(sk.bones[i].parentId);
  const glm::dquat parentWorld = parent == kNoBone ? glm::dquat{1, 0, 0, 0} : frames[parent].rotation;
  BoneAngles a = limitedAngles(sk.bones[i].limits, poseForWorldRotation(sk.bones[i], parentWorld, turn * frames[i].rotation));
  return BonePose{boneId, a.yaw, a.pitch, a.roll};
}

namespace {

// Bends a two-bone limb to `goal` towards the side `side` (+1: the side its joint is on now, -1:
// the other side of the line from its root to the goal).
void bendLimb(const PosedInstance& p, const IkChain& chain, const std::vector<BoneFrame>& frames,
              const glm::dvec3& goal, double side, std::vector<glm::dquat>& rot) {
  const Skeleton& sk = p.model->skeleton;
  const glm::dvec3 root = frames[chain[0]].head, joint = frames[chain[1]].head;
  glm::dvec3 along = goal - root;
  if (glm::length(along) < 1e-9) along = frames[chain[0]].tail - root;
  along = glm::normalize(along);
  glm::dvec3 out = joint - (root + along * glm::dot(joint - root, along));
  if (glm::length(out) < 1e-6) {
    auto axis = viewAxis(p, joint);
    out = axis ? glm::cross(*axis, along) : glm::dvec3{0, -1, 0};
  }
  const double reach = sk.bones[chain[0]].length + sk.bones[chain[1]].length;
  const glm::dvec3 mid = root + along * glm::dot(joint - root, along);
  solveTwoBone(sk, rot, chain, goal, mid + side * glm::normalize(out) * reach);
}

std::vector<BonePose> posesOf(const Skeleton& sk, const IkChain& chain, const std::vector<glm::dquat>& rot) {
  std::vector<BonePose> out;
  for (std::size_t i : chain) {
    BoneAngles a = limitedAngles(sk.bones[i].limits, rot[i]);  // the form the limits allow
    out.push_back({sk.bones[i].id, a.yaw, a.pitch, a.roll});
  }
  return out;
}

}  // namespace

std::optional<std::vector<BonePose>> reachPose(const PosedInstance& p, const std::string& endBoneId,
                                               std::size_t chainLength, Vec2 target) {
  const Skeleton& sk = p.model->skeleton;
  const std::size_t end = sk.boneIndex(endBoneId);
  if (end == kNoBone || chainLength == 0) return std::nullopt;
  const IkChain chain = chainEndingAt(sk, end, chainLength);
  if (chain.empty()) return std::nullopt;
  std::vector<glm::dquat> rot = rotationsOf(p);
  std::vector<BoneFrame> frames;
  boneFrames(sk, rot, frames);
  auto goal = modelPointUnder(p, frames[end].tail, target);
  if (!goal) return std::nullopt;
  if (chain.size() == 2) bendLimb(p, chain, frames, *goal, 1.0, rot);  // the way the limb bends now
  else solveChain(sk, rot, chain, *goal);
  return posesOf(sk, chain, rot);
}

std::optional<std::vector<BonePose>> flippedBendPose(const PosedInstance& p, const std::string& endBoneId) {
  const Skeleton& sk = p.model->skeleton;
  const std::size_t end = sk.boneIndex(endBoneId);
  if (end == kNoBone) return std::nullopt;
  const IkChain chain = chainEndingAt(sk, end, 2);
  if (chain.size() != 2) return std::nullopt;
  std::vector<glm::dquat> rot = rotationsOf(p);
  std::vector<BoneFrame> frames;
  boneFrames(sk, rot, frames);
  bendLimb(p, chain, frames, frames[end].tail, -1.0, rot);
  return posesOf(sk, chain, rot);
}

}  // namespace ink
