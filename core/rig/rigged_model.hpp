#pragma once
// Level 2 frame evaluation of a rigged model: the skeleton posed (FK), every bound part seen
// from the camera through its own bone (its yaw and pitch relative to the camera pick and blend
// the part's extremes through level-1 in-betweening; the bone's turn in the picture plane and
// its projected head place the drawing), and the parts drawn back to front by bone depth,
// with hysteresis and the animator's overrides.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/anim/drawing_reshape.hpp"
#include "core/anim/scene.hpp"
#include "core/geom/vec2.hpp"
#include "core/model/drawing_transform.hpp"
#include "core/model/inbetween_cache.hpp"
#include "core/model/model.hpp"
#include "core/rig/bone.hpp"
#include "core/rig/forward_kinematics.hpp"

namespace ink {

/// One bound part, or the curves no bone carries, as the camera sees it at one frame.
struct PartView {
  std::string partId;          // "" for the curves no bone carries
  std::string boneId;          // "" for those
  std::vector<double> coords;  // the channel coords its drawing is in-betweened at
  double depth = 0;            // camera-space depth of its bone's midpoint (unbound: the instance origin's), px
  DrawingTransform place;      // its bind-space drawing (model px) to the screen (scene px)
  Vec2 drawnHead{0, 0};        // where that drawing has its bone's rest head (model px)
  std::vector<Stroke> drawing; // the drawing: its in-between at coords, bind space, not reshaped
};

/// A bone of a posed instance on the screen (for the overlay and on-canvas posing).
struct ScreenBone {
  std::string boneId;
  Vec2 head{0, 0}, tail{0, 0};  // scene px, as drawn in the camera view
  double depth = 0;             // of its midpoint
  bool inFront = false;         // both ends in front of the camera
};

class RiggedModel {
 public:
  /// Precomputes everything that does not depend on the frame: per bound part an in-between
  /// cache of the extremes drawn for it (Extreme::partCoords; the model's whole extremes when
  /// none lists it), one for the curves no bone carries, the skeleton's rest frames.
  void build(const Model& model, const Skeleton& skeleton);
  /// The model has bones (else use the level-1 path).
  bool rigged() const;
  /// Upper bound of the strokes evaluateInto writes.
  std::size_t curveCount() const;
  /// Ids of the views, in the model's part order ("" last, for unbound curves, when there are any).
  const std::vector<std::string>& viewIds() const;

  /// Each part's view of `instance` (already animated to its frame: its "bone:" values are
  /// its pose, core/rig/bone_property.hpp) from `camera`.
  void partViews(const Instance& instance, const Camera& camera, std::vector<PartView>& out);
  /// The instance's posed bones projected.
  std::vector<ScreenBone> screenBones(const Instance& instance, const Camera& camera);

  /// Writes the instance's drawing into out[at ..] (grown as needed, never shrunk), part by
  /// part back to front; returns how many strokes. `order` holds, on entry, the previous
  /// frame's order of views (indices into viewIds(); empty on the first frame) for the
  /// hysteresis, and on exit this frame's. `frame` is for the overrides' frame ranges. An
  /// instance with its whole skeleton at rest, no override in range and no part drawn from
  /// extremes of its own gives, curve for curve, the level-1 drawing of the unbound model
  /// placed the same way. Parts with extremes of their own (Extreme::partCoords) are drawn
  /// from them, placed by their bones, at rest as posed, so a pose a hair off rest never pops.
  /// `reshape` (may be null) changes each part's drawing in bind space before its bones place
  /// it (the whole drawing, in model px, when the model is drawn as its level-1 self).
  std::size_t evaluateInto(const Instance& instance, const Camera& camera, double frame,
                           std::vector<std::size_t>& order, std::vector<Stroke>& out, std::size_t at,
                           const DrawingReshape* reshape = nullptr);
  /// The views as the last evaluateInto drew them, back to front: `order` after the overrides.
  /// (`order` itself carries the depth order with its hysteresis, so an override's range ends
  /// where the animator put its end.)
  const std::vector<std::size_t>& drawnOrder() const;

  RiggedModel();
  ~RiggedModel();
  RiggedModel(RiggedModel&&) noexcept;
  RiggedModel& operator=(RiggedModel&&) noexcept;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ink
