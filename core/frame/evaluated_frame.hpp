#pragma once
// One frame of the animation as data: per instance what it looks like (its channel coords,
// depth, placement, its strokes in the frame's drawing, a rigged model's drawing order of
// parts), and the drawing itself, back to front.
#include <cstddef>
#include <string>
#include <vector>

#include "core/anim/projection.hpp"
#include "core/stroke/stroke.hpp"

namespace ink {

/// What one instance looks like at one frame.
struct EvaluatedInstance {
  std::string instanceId;
  std::vector<double> coords;  // channel values of its model (yaw, pitch relative to the camera, custom)
  double depth = 0;            // distance from the camera along its view axis (for ordering instances)
  Placement placement;         // where its drawing went on the screen
  std::size_t firstStroke = 0, strokeCount = 0;  // its strokes in EvaluatedFrame::drawing
  /// A rigged model's parts as drawn, back to front (part ids; "" = the curves no bone
  /// carries); empty for a model without a skeleton.
  std::vector<std::string> partOrder;
  /// A phenomenon's particles alive at this frame (0 for any other model); their strokes all
  /// count as the first instance's of its block of phenomena (docs/gas.md, "Drawing a frame").
  std::size_t particles = 0;
};

struct EvaluatedFrame {
  std::vector<EvaluatedInstance> instances;  // back to front
  std::vector<Stroke> drawing;  // every instance's in-between, placed in screen-aligned scene px, back to front
};

}  // namespace ink
