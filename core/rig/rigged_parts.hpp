#pragma once
// Inside RiggedModel (rigged_model.hpp): what build() precomputes for a rigged model and the
// memory one frame reuses, shared by the files that evaluate it (part_caches.cpp builds,
// rigged_views.cpp sees the bones from the camera, rigged_order.cpp orders, rigged_weights.cpp
// blends two bones, rigged_model.cpp draws).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include "core/anim/projection.hpp"
#include "core/anim/view_angles.hpp"
#include "core/model/inbetween_cache.hpp"
#include "core/model/model.hpp"
#include "core/rig/bone_property.hpp"
#include "core/rig/forward_kinematics.hpp"

namespace ink {

/// A bound part, a curve bound on its own, or the curves no bone carries: drawn as one unit,
/// from its own in-between cache.
struct RiggedView {
  std::string id;               // part id, curve id, or "" for the unbound curves
  std::size_t bone = kNoBone;   // kNoBone for the unbound curves
  std::size_t second = kNoBone; // the bone sharing its points by `weights`
  std::vector<WeightKnot> weights;
  InbetweenCache cache;
  bool own = false;             // drawn from extremes of its own (partCoords), in place
  bool smooth = false;          // the cache blends with the Smooth mode's weights
  // Per extreme of the cache: where its drawing has the rest head of the bone, of the second bone.
  std::vector<Vec2> heads, secondHeads;
  // This frame:
  std::vector<double> coords;
  Blend blend;                       // the cache's linear blend at coords (its heads and drawing use it)
  std::vector<ExtremeWeight> shapes; // the Smooth mode's shape weights at coords, when smooth
  Vec2 drawnHead{0, 0}, drawnSecondHead{0, 0};  // where the in-between at `coords` has them: blended
  double depth = 0;
  DrawingTransform place;       // by its bone (or the instance's placement when at rest)
  bool visible = true;          // its bone's head is in front of the camera
};

/// A posed bone as the camera sees it at one frame.
struct BoneView {
  ViewAngles angles;            // of its rest-relative frame from the camera (roll: with the instance's)
  double rollCos = 1, rollSin = 0;  // of angles.roll, for every placement by this bone
  glm::dmat3 restRelative{1.0}; // posed * rest^-1, turned by the instance: carries its bind-space drawing
  // restRelative's model axes to the axes of the drawing it is seen in: only for a bone that
  // shares a part with a second bone (the one use), else left as it was.
  glm::dmat3 toDrawing{1.0};
  ProjectedPoint head, tail;    // pictures turned by the instance's roll about its origin
  double depth = 0;             // camera-space depth of its midpoint
  bool atRest = true;           // it and every ancestor unposed
};

/// An order override with its names resolved to indices at build time.
struct ResolvedOverride {
  OrderOverrideKind kind = OrderOverrideKind::InFront;
  std::size_t extreme = kNoBone;  // ExtremeOrder: index among the whole-model extremes
  std::size_t front = kNoBone, back = kNoBone;  // InFront: views
  std::size_t channel = kNoBone;  // kNoBone: a range of frames
  bool periodic = false;
  double from = 0, to = 0;
};

struct RiggedParts {
  std::vector<Channel> channels;
  Skeleton skeleton;
  std::vector<std::size_t> parents;  // by bone: parent index or kNoBone
  std::vector<BoneFrame> rest;
  std::vector<RiggedView> views;
  std::vector<std::string> ids;
  InbetweenCache whole;  // every curve over the whole-model extremes: the level-1 drawing
  std::vector<std::vector<std::size_t>> extremeOrder;  // per whole-model extreme: views by their first curve
  std::vector<ResolvedOverride> overrides;
  std::size_t curveCount = 0;

  // One frame's memory, kept so a warm frame allocates little.
  std::vector<glm::dquat> pose;
  PoseScratch poseScratch;
  std::vector<BoneFrame> frames;
  std::vector<BoneView> bones;
  std::vector<double> depths;
  std::vector<std::size_t> drawn;  // the last evaluation's views, back to front
  std::vector<double> coords;      // the instance's own channel coords
  ViewAngles angles;               // the instance's view angles
  ProjectedPoint origin;           // the instance's origin
  Placement placement;             // the instance's level-1 placement
  bool skeletonAtRest = true;
};

/// Builds everything but the frame memory (part_caches.cpp).
void buildParts(const Model& model, const Skeleton& skeleton, RiggedParts& parts);

/// Poses the skeleton of `instance` and sees every bone and view from `camera`: bone views,
/// each view's coords, placement, depth (rigged_views.cpp).
void seeFrame(RiggedParts& parts, const Instance& instance, const Camera& camera);

/// The views back to front: by depth with hysteresis from `previous` (empty: from the nearest
/// whole extreme's order) into `automatic`, then the
/// overrides applied into parts.drawn (rigged_order.cpp). The hysteresis follows the automatic
/// order, so an override's range ends where the animator put its end.
void orderViews(RiggedParts& parts, double frame, const std::vector<std::size_t>& previous,
                std::vector<std::size_t>& automatic);
/// True when some InFront override is in range at `frame`.
bool inFrontInRange(const RiggedParts& parts, double frame);
/// The nearest whole-model extreme to the instance's own coords, or kNoBone without any.
std::size_t nearestWholeExtreme(const RiggedParts& parts);

/// Places a view's bind-space strokes by its two bones: each control point q goes to
/// w1 T1(q) + w2 T2(q), its weights from its place along the first bone as the drawing shows
/// it at rest (rigged_weights.cpp).
void placeWeighted(std::span<Stroke> strokes, const RiggedParts& parts, const RiggedView& view,
                   const DrawingTransform& second);
/// The axes of a drawing at view (yaw, pitch): the front's model axes turned as the camera that
/// sees the model at those angles upright sees them (the level-1 convention).
glm::dmat3 drawingAxesAt(double yaw, double pitch);
/// Sets view.blend (and view.shapes, Smooth) at view.coords: what its cache's evaluateInto
/// would find there, found once for its heads and its drawing.
void blendAt(RiggedView& view);
/// Sets view.drawnHead and drawnSecondHead (after blendAt): its heads blended at view.coords with the weights its
/// cache gives the curves there, so placing relative to them is placing each extreme's drawing
/// relative to its own head.
void blendHeads(RiggedView& view);
/// A posed bone's placement of a drawing that has the bone's rest head at `drawnHead`:
/// q -> its projected head + scale R(roll) (q - drawnHead) (rigged_views.cpp).
DrawingTransform boneTransform(const RiggedParts& parts, std::size_t bone, Vec2 drawnHead);
/// How a two-bone view's second bone places the view's drawing: the instance's placement when
/// that bone is at rest and the view is drawn from whole-model extremes, else boneTransform
/// relative to where the drawing has that bone's head.
DrawingTransform secondTransform(const RiggedParts& parts, const RiggedView& view);

}  // namespace ink
