#include "core/editor/skeleton_overlay.hpp"

#include <algorithm>
#include <unordered_set>

namespace ink {

namespace {

// A light bone on a dark outline reads over any ink colour and over paper alike.
const Rgba kBoneColor{0.72f, 0.95f, 0.78f, 1.0f};
const Rgba kSelectedColor{1.0f, 0.72f, 0.1f, 1.0f};
const Rgba kOutline{0.08f, 0.1f, 0.12f, 0.9f};
const Rgba kFirstBone{0.1f, 0.3f, 1.0f, 1.0f};
const Rgba kSecondBone{0.95f, 0.1f, 0.1f, 1.0f};
constexpr float kLineCss = 2.0f, kSelectedLineCss = 3.0f;  // the bone's light line
constexpr float kOutlineCss = 2.5f;  // dark border added around the light line and joints
constexpr double kBoneWidthCss = 18.0;  // widest point: wider than a thick stroke, so it frames it
constexpr double kWidestAt = 0.2;      // of the bone's length from the head

Rgba mixColor(Rgba a, Rgba b, double t) {
  auto m = [&](float x, float y) { return float(x + (y - x) * t); };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b), m(a.a, b.a)};
}

}  // namespace

void drawBone(Vec2 head, Vec2 tail, bool highlighted, double cssToScene, Overlay& out) {
  const Rgba color = highlighted ? kSelectedColor : kBoneColor;
  const float width = highlighted ? kSelectedLineCss : kLineCss;
  const Vec2 d = tail - head;
  const double len = glm::length(d);
  OverlayLine shape;
  if (len > 1e-9) {
    const double half = std::min(kBoneWidthCss * cssToScene, 0.3 * len) / 2;
    const Vec2 side = Vec2(-d.y, d.x) / len * half, wide = head + d * kWidestAt;
    shape.points = {head, wide + side, tail, wide - side};
    shape.closed = true;
  } else {
    shape.points = {head, tail};
  }
  // The same tapered shape twice: dark and wide under light and narrow.
  OverlayLine outline = shape;
  outline.color = kOutline;
  outline.widthPx = width + 2 * kOutlineCss;
  shape.color = color;
  shape.widthPx = width;
  out.lines.push_back(std::move(outline));
  out.lines.push_back(std::move(shape));
  // Joints: a coloured ring (white middle) on a dark disc; the head larger than the tail.
  const float headPx = highlighted ? 11.0f : 10.0f, tailPx = highlighted ? 9.0f : 8.0f;
  out.handles.push_back({head, headPx + 2 * kOutlineCss, HandleShape::Circle, kOutline});
  out.handles.push_back({head, headPx, HandleShape::Circle, color});
  out.handles.push_back({tail, tailPx + 2 * kOutlineCss, HandleShape::Circle, kOutline});
  out.handles.push_back({tail, tailPx, HandleShape::Circle, color});
}

void drawSkeleton(const Skeleton& skeleton, const std::vector<BoneFrame>& frames, const std::string& selected,
                  double cssToScene, Overlay& out) {
  for (std::size_t i = 0; i < skeleton.bones.size() && i < frames.size(); ++i) {
    const BoneFrame& f = frames[i];
    drawBone({f.head.x, f.head.y}, {f.tail.x, f.tail.y}, skeleton.bones[i].id == selected, cssToScene, out);
  }
}

double secondWeightAt(const BoneBinding& binding, double at) {
  if (binding.secondBoneId.empty()) return 0;
  return weightsAt(binding.weights, at).second;
}

void drawWeights(const DocumentModel& model, const std::vector<Stroke>& curves, Overlay& out) {
  const Skeleton& sk = model.skeleton;
  const std::vector<BoneFrame> frames = restFrames(sk);
  for (const BoneBinding& b : sk.bindings) {
    const std::size_t bone = sk.boneIndex(b.boneId);
    if (bone == kNoBone) continue;
    std::unordered_set<std::string> held;
    if (!b.curveId.empty()) held.insert(b.curveId);
    for (const Part& p : model.parts)
      if (p.id == b.partId) held.insert(p.curveIds.begin(), p.curveIds.end());
    // Places along the rest bone, measured in the drawing plane.
    const Vec2 head{frames[bone].head.x, frames[bone].head.y};
    const Vec2 along = Vec2{frames[bone].tail.x, frames[bone].tail.y} - head;
    const double len2 = lengthSquared(along);
    for (const Stroke& s : curves) {
      if (!s.visible || !held.count(s.id)) continue;
      for (const Vec2& p : s.path.points) {
        const double at = len2 > 0 ? glm::dot(p - head, along) / len2 : 0;
        const double second = std::clamp(secondWeightAt(b, at), 0.0, 1.0);
        out.handles.push_back({p, 5.0f, HandleShape::Circle, mixColor(kFirstBone, kSecondBone, second)});
      }
    }
  }
}

void drawScreenBones(const std::vector<ScreenBone>& bones, const std::string& selected, double cssToScene,
                     Overlay& out) {
  for (const ScreenBone& b : bones)
    if (b.inFront) drawBone(b.head, b.tail, b.boneId == selected, cssToScene, out);
}

}  // namespace ink
