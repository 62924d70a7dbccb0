#pragma once
// Approximate 3D models as the project holds them (dissertation chapter 5): rounded 3D objects
// built from closed forms the animator sketched, how each extreme poses them, and the paint
// laid on their surfaces. Plain values: the document holds them on a model, the file format
// saves them, the frame and the studio read them. The meshes, silhouettes and the particles'
// place in each extreme are derived from these (docs/approximate-3d.md), never saved.
//
// 3D frame: the scene's (core/anim/rotation.hpp): x right, y down, z away from the viewer. A
// source stroke lies in the drawing plane z = 0 in model px; the front of an object faces -z.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/stroke/stroke.hpp"

namespace ink {

/// How an object is built from its source stroke.
enum class ApproxShape {
  Auto = 0,       // an ellipsoid when the stroke is close to an ellipse, else inflated
  Ellipsoid = 1,  // the ellipse fitted to the stroke, its depth the smaller semi-axis
  Inflated = 2,   // the outline inflated: wide areas fat, narrow ones thin
};

struct ApproxObject {
  std::string id;    // stable, unique in the model
  std::string name;  // "head", "nose", ...
  /// The closed form it was built from, at rest (model px, the drawing plane). Redrawing the
  /// outline replaces it; the object follows.
  Stroke source;
  ApproxShape shape = ApproxShape::Auto;
  double depth = 1;  // the depth as a share of the profile's (0.05..4): < 1 flatter, > 1 deeper
  bool operator==(const ApproxObject&) const = default;
};

/// An affine placement in 3D: scale, then rotate (yaw, pitch, roll in degrees, the order of
/// core/anim/rotation.hpp rotationOf), then translate, about a centre (see ApproxPose).
struct Transform3 {
  glm::dvec3 translate{0, 0, 0};  // model px
  glm::dvec3 rotate{0, 0, 0};     // yaw, pitch, roll (degrees)
  glm::dvec3 scale{1, 1, 1};      // > 0
  bool operator==(const Transform3&) const = default;
};

/// How one extreme shows the objects: the whole model turned about the model's pivot, each
/// object placed about its own centre (the centre of its source outline's bounding box, z = 0):
///   view(p) = pivot + M.translate + M.R M.S (O(p) - pivot),
///   O(p)    = c + O.translate + O.R O.S (p - c).
struct ApproxPose {
  std::string extremeId;           // an extreme of the model
  Transform3 model;
  std::vector<Transform3> objects; // one per ApproxSpec::objects, in that order
  bool operator==(const ApproxPose&) const = default;
};

/// A particle of paint on an object's surface (Listing 5.1: the brush, the position and the
/// orientation), in the object's own space at rest.
struct SurfaceParticle {
  std::uint32_t object = 0;   // index into ApproxSpec::objects
  glm::vec3 position{0, 0, 0};  // on the surface, or off it by the furry edge's offset (below)
  glm::vec3 normal{0, 0, -1};   // the surface's outward unit normal there
  float radius = 1;   // the dab's radius in object px (scaled with the object)
  float opacity = 1;  // the dab's own opacity (pressure, colour alpha)
  float angle = 0;    // the tip's rotation in the picture (radians) as painted
  bool operator==(const SurfaceParticle&) const = default;
};

/// One stroke of paint: the brush it was painted with and its particles, drawn right after its
/// primitive in the drawing order (dissertation 5.3.3), or on top of the model when it has none.
struct PaintStroke {
  std::string id;         // stable, unique in the document (the frame's stroke id)
  std::string primitive;  // the curve (stroke id of the model) it belongs to; "" = on top
  StrokeStyle style;      // colour and brush (Paint, Air, a PNG tip); Solid paints as Paint
  std::vector<SurfaceParticle> particles;
  bool operator==(const PaintStroke&) const = default;
};

/// A silhouette copied into the extremes keeps one curve id per (object, rank), so every
/// extreme's copy is the same curve and in-betweening matches them. Rank 0 is the object's
/// longest visible run of outline, 1 the next, ...
struct SilhouetteCurve {
  std::string objectId;
  std::uint32_t rank = 0;
  std::string curveId;
  bool operator==(const SilhouetteCurve&) const = default;
};

struct ApproxSpec {
  std::vector<ApproxObject> objects;
  std::vector<ApproxPose> poses;  // at most one per extreme; an extreme without one poses nothing
  glm::dvec3 pivot{0, 0, 0};      // what the model turns about (set when the first object is made)
  std::vector<PaintStroke> paint;
  std::vector<SilhouetteCurve> silhouettes;

  bool empty() const { return objects.empty(); }
  /// The pose of an extreme, if it has one.
  const ApproxPose* poseOf(const std::string& extremeId) const;

  // Out of line (approx_spec.cpp), as GasSpec's: every model holds one.
  ApproxSpec();
  ApproxSpec(const ApproxSpec&);
  ApproxSpec(ApproxSpec&&) noexcept;
  ApproxSpec& operator=(const ApproxSpec&);
  ApproxSpec& operator=(ApproxSpec&&) noexcept;
  ~ApproxSpec();
  bool operator==(const ApproxSpec&) const;
};

}  // namespace ink
