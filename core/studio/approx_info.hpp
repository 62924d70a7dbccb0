#pragma once
// A model's approximate 3D objects as the 3D section shows them (docs/approximate-3d.md, "In the
// studio"): plain values built from the document and the studio's 3D modes. Transforms cross as
// nine numbers: translate x, y, z (model px), rotate yaw, pitch, roll (degrees), scale x, y, z.
#include <string>
#include <vector>

#include "core/base/fields.hpp"

namespace ink {

struct ApproxObjectInfo {
  std::string id, name;
  std::string shape;              // "auto", "ellipsoid", "inflated"
  double depth = 1;
  int triangles = 0;              // of its mesh (0: its outline does not build)
  bool ellipsoid = false;         // built as an ellipsoid
  std::string problem;            // why it does not build ("" when it does)
  std::vector<double> transform;  // in the extreme edited (rest when it has no pose)
  static constexpr auto fields() {
    return std::tuple{field("id", &ApproxObjectInfo::id),           field("name", &ApproxObjectInfo::name),
                      field("shape", &ApproxObjectInfo::shape),     field("depth", &ApproxObjectInfo::depth),
                      field("triangles", &ApproxObjectInfo::triangles), field("ellipsoid", &ApproxObjectInfo::ellipsoid),
                      field("problem", &ApproxObjectInfo::problem), field("transform", &ApproxObjectInfo::transform)};
  }
  bool operator==(const ApproxObjectInfo&) const = default;
};

struct PaintStrokeInfo {
  std::string id;
  std::string primitive;  // the curve it is drawn after ("" = on top)
  int particles = 0;
  static constexpr auto fields() {
    return std::tuple{field("id", &PaintStrokeInfo::id), field("primitive", &PaintStrokeInfo::primitive),
                      field("particles", &PaintStrokeInfo::particles)};
  }
  bool operator==(const PaintStrokeInfo&) const = default;
};

struct ApproxInfo {
  std::string modelId, name;
  std::string extreme;                 // the extreme edited ("" when none is)
  bool posed = false;                  // it has a pose of its own (else the objects are at rest)
  std::vector<double> modelTransform;  // the whole model's, in that extreme
  std::vector<double> pivot;           // x, y, z
  std::vector<ApproxObjectInfo> objects;
  std::vector<PaintStrokeInfo> paint;
  int particles = 0;                   // every paint stroke's
  int silhouetteCurves = 0;            // curves recorded as copies of the silhouettes
  std::string mode;                    // "draw", "object", "paint"
  std::string selectedObject;          // "" = the whole model
  std::string primitive;               // what new paint is drawn after ("" = on top)
  bool showSilhouettes = true;
  static constexpr auto fields() {
    return std::tuple{field("modelId", &ApproxInfo::modelId),
                      field("name", &ApproxInfo::name),
                      field("extreme", &ApproxInfo::extreme),
                      field("posed", &ApproxInfo::posed),
                      field("modelTransform", &ApproxInfo::modelTransform),
                      field("pivot", &ApproxInfo::pivot),
                      field("objects", &ApproxInfo::objects),
                      field("paint", &ApproxInfo::paint),
                      field("particles", &ApproxInfo::particles),
                      field("silhouetteCurves", &ApproxInfo::silhouetteCurves),
                      field("mode", &ApproxInfo::mode),
                      field("selectedObject", &ApproxInfo::selectedObject),
                      field("primitive", &ApproxInfo::primitive),
                      field("showSilhouettes", &ApproxInfo::showSilhouettes)};
  }
  bool operator==(const ApproxInfo&) const = default;
};

}  // namespace ink
