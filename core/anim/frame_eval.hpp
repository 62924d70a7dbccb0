#pragma once
// One frame of the animation: time → channel values and camera → per instance the relative
// yaw/pitch and custom channels → in-between drawing → placed on screen.
#include <string>
#include <vector>

#include "core/anim/projection.hpp"
#include "core/anim/scene.hpp"
#include "core/anim/timeline.hpp"
#include "core/model/model.hpp"

namespace ink {

/// What one instance looks like at one frame.
struct InstancePose {
  std::string instanceId;
  std::vector<double> coords;  // channel values of its model (yaw, pitch relative to the camera, custom)
  double depth = 0;            // distance from the camera along its view axis (for ordering instances)
  Placement placement;         // where its drawing went on the screen
  std::size_t firstStroke = 0, strokeCount = 0;  // its strokes in EvaluatedFrame::drawing
  /// A rigged model's parts as drawn, back to front (part ids; "" = the curves no bone
  /// carries); empty for a model without a skeleton.
  std::vector<std::string> partOrder;
};

struct EvaluatedFrame {
  std::vector<InstancePose> poses;  // back to front
  std::vector<Stroke> drawing;      // every instance's in-between, placed in screen-aligned scene px, back to front
};

/// Evaluates `frame` of the scene: all tracks at that frame applied to the instances and the
/// camera, each instance's channel coordinates from its orientation relative to the camera,
/// its in-between drawing projected and placed. Instances whose model is missing, or whose
/// origin is behind the camera, are left out. For playback use FrameEvaluator, which keeps the
/// models' in-between caches between frames.
EvaluatedFrame evaluateFrame(const std::vector<Model>& models, const Scene& scene,
                             const Timeline& timeline, double frame);

}  // namespace ink
