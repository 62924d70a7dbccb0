#pragma once
// A 3D skeleton (level 2): bones in a hierarchy, the parts and curves they carry, and the
// animator's overrides of the automatic drawing order. Pure data; the maths is in
// forward_kinematics, inverse_kinematics and depth_order.
//
// Frames: model px, +x right, +y down (as on paper), +z away from the viewer (the scene's
// convention). A bone's own frame has its origin at the bone's head and the bone along +x.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace ink {

inline constexpr std::size_t kNoBone = static_cast<std::size_t>(-1);

/// Limits of a bone's pose rotation, as yaw / pitch / roll (degrees, rig/bone_rotation.hpp
/// order) relative to its rest. Only used when `on`; the IK solvers respect them, and posing
/// by hand is clamped to them.
struct JointLimits {
  bool on = false;
  double minYaw = -180, maxYaw = 180;
  double minPitch = -90, maxPitch = 90;
  double minRoll = -180, maxRoll = 180;
  bool operator==(const JointLimits&) const = default;
};

struct Bone {
  std::string id;        // "b<N>"
  std::string name;
  std::string parentId;  // "" for a root
  /// Where the head sits: in the parent's frame (a bone dragged out of a joint sits at the
  /// parent's tail, (parent length, 0, 0)); for a root, in model px.
  glm::dvec3 head{0, 0, 0};
  /// Orientation of the bone's frame relative to its parent's frame (a root: to the model's),
  /// unit quaternion. Quaternions because out-of-plane rest orientations must compose without
  /// gimbal trouble; the UI shows them as yaw / pitch / roll.
  glm::dquat rest{1, 0, 0, 0};
  double length = 50;  // px, > 0
  JointLimits limits;
  bool operator==(const Bone&) const = default;
};

/// How much two bones hold a point, at one place along the binding's bone (0 = its head,
/// 1 = its tail, measured on the rest bone in the drawing plane): `first` for the bone,
/// `second` for the second bone; both >= 0 and summing to 1. Between knots the weights are
/// linear; beyond the ends they stay as at the nearest knot.
struct WeightKnot {
  double at = 0;
  double first = 1, second = 0;
  bool operator==(const WeightKnot&) const = default;
};

/// The (first, second) weights at place `at` along the bone by those rules; (1, 0) without knots.
/// Inline: a two-bone part asks it for every control point of every frame.
inline std::pair<double, double> weightsAt(const std::vector<WeightKnot>& knots, double at) {
  if (knots.empty()) return {1, 0};
  if (at <= knots.front().at) return {knots.front().first, knots.front().second};
  for (std::size_t k = 1; k < knots.size(); ++k) {
    const WeightKnot& a = knots[k - 1];
    const WeightKnot& b = knots[k];
    if (at > b.at) continue;
    const double span = b.at - a.at;
    const double u = span > 0 ? (at - a.at) / span : 1;
    return {a.first + u * (b.first - a.first), a.second + u * (b.second - a.second)};
  }
  return {knots.back().first, knots.back().second};
}

/// A part (or one curve) carried by a bone. The curves stay stored in every extreme as drawn
/// with the skeleton at rest, which is the same as storing them in the bone's local frame:
/// a frame moves them by (posed bone) x (rest bone)^-1. Exactly one of partId / curveId is set.
struct BoneBinding {
  std::string partId;
  std::string curveId;
  std::string boneId;
  /// "" = carried rigidly by the bone; else the parent or a child of `boneId`, sharing the
  /// points by `weights` (a smooth elbow). The part's extremes still follow `boneId`.
  std::string secondBoneId;
  std::vector<WeightKnot> weights;  // ascending `at`; empty when secondBoneId is ""
  bool operator==(const BoneBinding&) const = default;
};

enum class OrderOverrideKind {
  ExtremeOrder,  // while `extremeId` is the nearest whole-model extreme, its stored order wins
  InFront,       // `frontPart` is drawn in front of `backPart` over a range
};

/// The animator overruling the automatic drawing order. Kept with the model's skeleton,
/// listed and removable in the UI; later overrides win over earlier ones.
struct OrderOverride {
  std::string id;  // "o<N>"
  OrderOverrideKind kind = OrderOverrideKind::InFront;
  std::string extremeId;            // ExtremeOrder
  std::string frontPart, backPart;  // InFront: part ids
  /// InFront range: "" = animation frames [from, to]; else a channel id of the model ("yaw",
  /// "pitch", a custom one) and the instance's value of it, from <= value <= to (for a yaw
  /// range with from > to, the range wraps through 360).
  std::string rangeChannel;
  double from = 0, to = 0;
  bool operator==(const OrderOverride&) const = default;
};

struct Skeleton {
  /// Parents always come before their children (the edits and the file reader keep it so),
  /// so forward kinematics is one pass.
  std::vector<Bone> bones;
  std::vector<BoneBinding> bindings;  // at most one per part and one per curve
  std::vector<OrderOverride> overrides;
  bool empty() const { return bones.empty(); }
  /// Index of the bone with this id, or kNoBone.
  std::size_t boneIndex(std::string_view id) const;
  bool operator==(const Skeleton&) const = default;
};

/// One bone of an instance's pose: its rotation relative to its rest orientation, as yaw,
/// pitch and roll in degrees (rig/bone_rotation.hpp order), the unit the timeline keys.
struct BonePose {
  std::string boneId;
  double yaw = 0, pitch = 0, roll = 0;
  bool operator==(const BonePose&) const = default;
};

}  // namespace ink
