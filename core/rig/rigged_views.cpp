// The posed skeleton seen from the camera: each bone's view angles (its rest-relative frame
// looked at along the line of sight to its head, as viewAngles does for an instance), its
// projected head and tail, the depth of its midpoint; each view's coords, placement and depth.
#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/rig/rigged_parts.hpp"
#include "core/anim/rotation.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/rig/bone_property.hpp"

namespace ink {

namespace {

bool isIdentity(const glm::dquat& q) { return q.w == 1 && q.x == 0 && q.y == 0 && q.z == 0; }

// The axes of the drawing a frame is seen in from the camera's direction (no parallax).
glm::dmat3 drawingAxes(const glm::dmat3& restRelative, const glm::dmat3& camera) {
  const glm::dvec3 forward = glm::transpose(restRelative) * camera[2];
  const double yaw = glm::degrees(std::atan2(-forward.x, forward.z));
  const double pitch = glm::degrees(std::asin(std::clamp(forward.y, -1.0, 1.0)));
  return drawingAxesAt(yaw, pitch);
}

// A projected scene point, its picture turned by the instance's roll about its origin (the
// instance's roll is a turn of its whole picture, as in level 1).
ProjectedPoint seen(const CameraView& view, const glm::dvec3& point, const Vec2& origin, double c, double s) {
  ProjectedPoint p = project(view, point);
  const Vec2 d = p.picture - origin;
  p.picture = origin + Vec2{c * d.x - s * d.y, s * d.x + c * d.y};
  return p;
}

}  // namespace

glm::dmat3 drawingAxesAt(double yaw, double pitch) { return glm::transpose(rotateY(-yaw) * rotateX(-pitch)); }

void blendAt(RiggedView& view) {
  const Surroundings& around = view.cache.surroundings();
  around.linearInto(view.coords, view.blend);
  if (view.cache.smooth()) around.smoothInto(view.coords, view.shapes);
}

void blendHeads(RiggedView& view) {
  if (view.heads.size() <= 1) {
    view.drawnHead = view.heads.empty() ? Vec2{0, 0} : view.heads[0];
    view.drawnSecondHead = view.secondHeads.empty() ? Vec2{0, 0} : view.secondHeads[0];
    return;
  }
  // The weights the cache blends control points with: the shape weights (Smooth: per axis
  // splines) normalised, the linear ones if those sum to nothing.
  const std::vector<ExtremeWeight>* w = view.smooth ? &view.shapes : &view.blend.weights;
  double sum = 0;
  for (const ExtremeWeight& x : *w) sum += x.weight;
  if (!(sum > 0)) {
    w = &view.blend.weights, sum = 0;
    for (const ExtremeWeight& x : *w) sum += x.weight;
  }
  Vec2 h{0, 0}, h2{0, 0};
  for (const ExtremeWeight& x : *w) {
    if (x.weight == 0 || x.extreme >= view.heads.size()) continue;
    h += view.heads[x.extreme] * (x.weight / sum);
    h2 += view.secondHeads[x.extreme] * (x.weight / sum);
  }
  view.drawnHead = h, view.drawnSecondHead = h2;
}

DrawingTransform boneTransform(const RiggedParts& parts, std::size_t bone, Vec2 drawnHead) {
  const BoneView& b = parts.bones[bone];
  DrawingTransform t;
  const double scale = b.head.scale;
  t.c = b.rollCos * scale;
  t.s = b.rollSin * scale;
  const Vec2 h = drawnHead;
  t.origin = b.head.picture - Vec2{t.c * h.x - t.s * h.y, t.s * h.x + t.c * h.y};
  t.widthScale = float(scale);
  t.identity = false;
  return t;
}

DrawingTransform secondTransform(const RiggedParts& parts, const RiggedView& view) {
  if (parts.bones[view.second].atRest && !view.own) return drawingTransform(parts.placement);
  return boneTransform(parts, view.second, view.drawnSecondHead);
}

void seeFrame(RiggedParts& parts, const Instance& instance, const Camera& camera) {
  const CameraView view = cameraView(camera);
  parts.angles = viewAngles(instance, camera);
  parts.origin = project(view, instance.position);
  parts.placement = {parts.origin.picture, parts.origin.scale, parts.angles.roll, parts.origin.depth};
  instanceCoordsInto(parts.channels, instance, parts.angles, parts.coords);

  // Forward kinematics in model px; the instance's yaw and pitch turn the model in 3D.
  const Skeleton& sk = parts.skeleton;
  poseRotationsInto(sk, instance, parts.poseScratch, parts.pose);
  boneFrames(sk, parts.pose, parts.parents, parts.frames);
  const glm::dmat3 turn = rotateY(instance.orientation.yaw) * rotateX(instance.orientation.pitch);
  const glm::dmat3 cameraAxes = rotationOf(camera.orientation);
  const double rc = std::cos(glm::radians(instance.orientation.roll));
  const double rs = std::sin(glm::radians(instance.orientation.roll));
  parts.bones.resize(sk.bones.size());
  parts.skeletonAtRest = true;
  for (std::size_t i = 0; i < sk.bones.size(); ++i) {
    BoneView& b = parts.bones[i];
    const BoneFrame& f = parts.frames[i];
    const std::size_t parent = parts.parents[i];
    b.atRest = isIdentity(parts.pose[i]) && (parent == kNoBone || parent >= i || parts.bones[parent].atRest);
    parts.skeletonAtRest = parts.skeletonAtRest && b.atRest;
    // The frame that carries the bone's bind-space drawing: posed * rest^-1, in the scene.
    b.restRelative = turn * glm::mat3_cast(f.rotation * glm::inverse(parts.rest[i].rotation));
    const glm::dvec3 head = instance.position + turn * f.head;
    const glm::dvec3 tail = instance.position + turn * f.tail;
    b.angles = viewAnglesOf(b.restRelative, head, camera, cameraAxes);
    b.angles.roll += instance.orientation.roll;
    b.rollCos = std::cos(glm::radians(b.angles.roll));
    b.rollSin = std::sin(glm::radians(b.angles.roll));
    b.head = seen(view, head, parts.origin.picture, rc, rs);
    b.tail = seen(view, tail, parts.origin.picture, rc, rs);
    b.depth = (view.sceneToCamera * ((head + tail) * 0.5 - view.position)).z;
  }

  for (RiggedView& v : parts.views) {
    v.visible = true;
    if (v.bone != kNoBone && v.second != kNoBone) {  // placeWeighted reads it, nothing else
      BoneView& first = parts.bones[v.bone];
      first.toDrawing = drawingAxes(first.restRelative, cameraAxes);
    }
    // A part drawn from whole-model extremes with its chain at rest is its level-1 self; one
    // drawn in place is always placed by its bone (its head is only where the front has it).
    if (v.bone == kNoBone || (parts.bones[v.bone].atRest && !v.own)) {
      v.coords = parts.coords;
      blendAt(v);
      blendHeads(v);
      v.place = drawingTransform(parts.placement);
      v.depth = v.bone == kNoBone ? parts.origin.depth : parts.bones[v.bone].depth;
      continue;
    }
    const BoneView& b = parts.bones[v.bone];
    instanceCoordsInto(parts.channels, instance, b.angles, v.coords);
    blendAt(v);
    blendHeads(v);
    v.place = boneTransform(parts, v.bone, v.drawnHead);
    v.depth = b.depth;
    v.visible = b.head.inFront;
  }
}

}  // namespace ink
