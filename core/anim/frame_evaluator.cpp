#include "core/anim/frame_evaluator.hpp"

#include <algorithm>

#include "core/anim/scene_at_frame.hpp"
#include "core/anim/view_angles.hpp"

namespace ink {

void FrameEvaluator::setModels(const std::vector<Model>& models) {
  models_.clear();
  modelIndex_.clear();
  for (const Model& m : models) {
    if (!modelIndex_.emplace(m.id, models_.size()).second) continue;  // first model with an id wins
    auto entry = std::make_unique<ModelEntry>();
    entry->channels = m.channels;
    entry->cache.build(m);
    models_.push_back(std::move(entry));
  }
}

const EvaluatedFrame& FrameEvaluator::evaluate(const Scene& scene, const Timeline& timeline, double frame) {
  const Scene animated = sceneAtFrame(scene, timeline, frame);
  const CameraView view = cameraView(animated.camera);

  // Poses first (cheap), so the drawing can be built back to front in one pass.
  struct Pending {
    std::size_t instance, model;
  };
  std::vector<Pending> pending;
  frame_.poses.clear();
  for (std::size_t i = 0; i < animated.instances.size(); ++i) {
    const Instance& instance = animated.instances[i];
    auto m = modelIndex_.find(instance.modelId);
    if (m == modelIndex_.end()) continue;
    const ProjectedPoint origin = project(view, instance.position);
    if (!origin.inFront) continue;
    const ViewAngles angles = viewAngles(instance, animated.camera);
    InstancePose pose;
    pose.instanceId = instance.id;
    pose.coords = instanceCoords(models_[m->second]->channels, instance, angles);
    pose.depth = origin.depth;
    pose.placement = {origin.picture, origin.scale, angles.roll, origin.depth};
    frame_.poses.push_back(std::move(pose));
    pending.push_back({i, m->second});
  }
  std::vector<std::size_t> order(pending.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  // Deepest first; equal depths keep the scene's order.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return frame_.poses[a].depth > frame_.poses[b].depth;
  });

  std::vector<InstancePose> sorted;
  sorted.reserve(order.size());
  std::size_t strokes = 0;
  for (std::size_t k : order) {
    InstancePose& pose = frame_.poses[k];
    models_[pending[k].model]->cache.evaluate(pose.coords, scratch_);
    pose.firstStroke = strokes;
    pose.strokeCount = scratch_.size();
    if (frame_.drawing.size() < strokes + scratch_.size()) frame_.drawing.resize(strokes + scratch_.size());
    placeDrawingInto(scratch_, pose.placement, frame_.drawing, strokes);
    strokes += scratch_.size();
    sorted.push_back(std::move(pose));
  }
  frame_.poses = std::move(sorted);
  frame_.drawing.resize(strokes);
  return frame_;
}

}  // namespace ink
