#pragma once
// The camera's perspective: scene points to the picture, and an instance's drawing placed on
// the screen-aligned plane through its origin.
#include <optional>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "core/anim/scene.hpp"
#include "core/geom/vec2.hpp"
#include "core/model/drawing_transform.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// Focal length of the camera at zoom 1, scene px: its distance from the z = 0 plane at rest,
/// so that plane appears at scale 1.
inline constexpr double kRestFocalLength = 1000;

/// Points nearer than this to the camera (along its view axis, scene px) are behind it.
inline constexpr double kNearDepth = 1;

/// A camera ready to project: scene → camera frame, and the focal length.
struct CameraView {
  glm::dmat3 sceneToCamera{1.0};  // rotates scene offsets into the camera's frame
  glm::dvec3 position{0, 0, -1000};
  double focalLength = kRestFocalLength;  // px, 1000 × zoom
};
CameraView cameraView(const Camera& camera);

/// A projected point: picture position (scene px; the optical axis meets the picture at (0,0)),
/// depth along the view axis, and the scale a length at that depth is drawn at (f / depth).
struct ProjectedPoint {
  Vec2 picture{0, 0};
  double depth = 0;
  double scale = 0;
  bool inFront = false;  // depth >= kNearDepth; otherwise picture and scale are meaningless
};
ProjectedPoint project(const CameraView& view, const glm::dvec3& point);
/// The scene point (x, y) on the plane z = `depthZ` that the camera sees at picture position
/// `picture`: the inverse of project() for that plane. Nullopt where the line of sight misses the
/// plane in front of the camera (looking along it, or away from it).
std::optional<Vec2> pictureToPlane(const CameraView& view, Vec2 picture, double depthZ);

/// Where and how an instance's drawing goes on the screen: drawing point q (model px, relative
/// to the model's origin) lands at origin + scale · rotate(roll) · q.
struct Placement {
  Vec2 origin{0, 0};
  double scale = 1;
  double roll = 0;  // degrees, clockwise on screen
  double depth = 0;
};

/// The placement as a transform of the drawing (always applied, even when it is the identity).
DrawingTransform drawingTransform(const Placement& placement);

/// Moves strokes by `t`, control points and widths, in place (a drawing written unplaced, then
/// reshaped, is placed so).
void placeStrokes(std::span<Stroke> strokes, const DrawingTransform& t);

/// Moves a drawing from model px onto the screen: control points transformed, widths scaled.
/// Raw samples are dropped: they belong to the extreme the animator drew, not to this frame.
void placeDrawing(std::vector<Stroke>& drawing, const Placement& placement);

/// The same, writing the placed copy of `drawing` into out[at ..] (out must be large enough);
/// reuses the memory of the strokes already there.
void placeDrawingInto(const std::vector<Stroke>& drawing, const Placement& placement,
                      std::vector<Stroke>& out, std::size_t at);

}  // namespace ink
