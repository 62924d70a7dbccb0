#pragma once
// Where the picture lands in an exported file: a picture point p is at output px
// (p - field.lo) * scale (core/anim/camera_output.hpp), and curves are flattened finely
// enough for that scale.
#include "core/anim/camera_output.hpp"
#include "core/render/stroke_mesh.hpp"

namespace ink {

struct OutputFraming {
  Vec2 origin{0, 0};  // picture px shown at the output's top-left
  double scale = 1;   // output px per picture px

  explicit OutputFraming(const CameraOutput& output) : origin(outputField(output).lo), scale(outputScale(output)) {}
  Vec2 toOutput(Vec2 picture) const { return (picture - origin) * scale; }
  /// Flattening as the renderer does it, with output px as its device px: chords within
  /// kFlattenToleranceDevicePx (0.3) output px of the curve.
  TessellationScale tessellation() const { return {scale, kFlattenToleranceDevicePx}; }
};

}  // namespace ink
