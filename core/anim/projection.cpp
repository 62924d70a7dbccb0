#include "core/anim/projection.hpp"

#include <cmath>

#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/anim/rotation.hpp"

namespace ink {

CameraView cameraView(const Camera& camera) {
  CameraView v;
  v.sceneToCamera = glm::transpose(rotationOf(camera.orientation));
  v.position = camera.position;
  v.focalLength = kRestFocalLength * camera.zoom;
  return v;
}

ProjectedPoint project(const CameraView& view, const glm::dvec3& point) {
  const glm::dvec3 p = view.sceneToCamera * (point - view.position);
  ProjectedPoint out;
  out.depth = p.z;
  out.inFront = p.z >= kNearDepth;
  if (!out.inFront) return out;
  out.scale = view.focalLength / p.z;
  out.picture = Vec2{p.x, p.y} * out.scale;
  return out;
}

std::optional<Vec2> pictureToPlane(const CameraView& view, Vec2 picture, double depthZ) {
  // The line of sight through the picture point, in the camera's frame: (x, y, f); back in the
  // scene's by the inverse (transposed) rotation.
  const glm::dvec3 dir = glm::transpose(view.sceneToCamera) * glm::dvec3(picture.x, picture.y, view.focalLength);
  if (std::abs(dir.z) < 1e-12) return std::nullopt;
  const double t = (depthZ - view.position.z) / dir.z;
  if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
  const glm::dvec3 at = view.position + dir * t;
  if (project(view, at).depth < kNearDepth) return std::nullopt;
  return Vec2{at.x, at.y};
}

DrawingTransform drawingTransform(const Placement& p) {
  // Drawing point q -> origin + scale · rotate(roll) · q, as one 2×2 matrix.
  DrawingTransform t;
  t.origin = p.origin;
  t.c = std::cos(glm::radians(p.roll)) * p.scale;
  t.s = std::sin(glm::radians(p.roll)) * p.scale;
  t.widthScale = float(p.scale);
  t.identity = false;
  return t;
}

void placeStrokes(std::span<Stroke> strokes, const DrawingTransform& t) {
  for (Stroke& s : strokes) {
    for (Vec2& q : s.path.points) q = t(q);
    for (float& w : s.path.widths) w *= t.widthScale;
  }
}

void placeDrawing(std::vector<Stroke>& drawing, const Placement& placement) {
  const DrawingTransform place = drawingTransform(placement);
  for (Stroke& stroke : drawing) {
    stroke.samples.clear();
    for (Vec2& q : stroke.path.points) q = place(q);
    for (float& w : stroke.path.widths) w *= place.widthScale;
  }
}

void placeDrawingInto(const std::vector<Stroke>& drawing, const Placement& placement,
                      std::vector<Stroke>& out, std::size_t at) {
  const DrawingTransform place = drawingTransform(placement);
  for (std::size_t i = 0; i < drawing.size(); ++i) {
    const Stroke& from = drawing[i];
    Stroke& to = out[at + i];
    to.id = from.id;
    to.device = from.device;
    to.fit = from.fit;
    to.style = from.style;
    to.closed = from.closed;
    to.visible = from.visible;
    to.samples.clear();
    const std::size_t n = from.path.points.size();
    to.path.points.resize(n);
    for (std::size_t k = 0; k < n; ++k) to.path.points[k] = place(from.path.points[k]);
    to.path.widths.resize(from.path.widths.size());
    for (std::size_t k = 0; k < from.path.widths.size(); ++k)
      to.path.widths[k] = from.path.widths[k] * place.widthScale;
    to.path.alphas = from.path.alphas;
  }
}

}  // namespace ink
