#pragma once
// Where a point of an instance's drawing lands in the picture, placed as frame evaluation
// places the drawing (core/frame/frame_evaluator.cpp): origin + scale · rotate(roll) · point.
// The drawn path and its spacing chart follow this point, so they stay on the picture the
// instance shows however far the camera turns it on screen.
#include <optional>

#include "core/anim/projection.hpp"
#include "core/anim/scene.hpp"

namespace ink {

/// The picture position of drawing point `anchor` (model px from the model's origin) of
/// `instance` seen by `camera` (whose view is `view`); nullopt when the origin is behind it.
std::optional<Vec2> placedAnchor(const CameraView& view, const Camera& camera, const Instance& instance,
                                 Vec2 anchor);

/// The inverse on the plane z = instance.position.z: the origin position (x, y) at which the
/// anchor lands on `picture`. Nullopt where no such origin is in front of the camera.
std::optional<Vec2> originForAnchor(const CameraView& view, const Camera& camera, const Instance& instance,
                                    Vec2 anchor, Vec2 picture);

}  // namespace ink
