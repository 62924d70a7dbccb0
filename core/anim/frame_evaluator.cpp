#include "core/anim/frame_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <span>

#include "core/anim/rigged_parts.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/group/group_pose.hpp"
#include "core/anim/view_angles.hpp"

namespace ink {

namespace {

// The rigged instance's views as drawn, by id ("" = its unbound curves), into `out`.
void namesOf(const RiggedModel& rig, std::vector<std::string>& out) {
  const std::vector<std::size_t>& drawn = rig.drawnOrder();
  out.resize(drawn.size());
  for (std::size_t k = 0; k < drawn.size(); ++k) out[k] = rig.viewIds()[drawn[k]];
}

}  // namespace

void FrameEvaluator::setModels(const std::vector<Model>& models) {
  models_.clear();
  modelIndex_.clear();
  for (const Model& m : models) {
    if (!modelIndex_.emplace(m.id, models_.size()).second) continue;  // first model with an id wins
    auto entry = std::make_unique<ModelEntry>();
    entry->channels = m.channels;
    entry->groups = m.groups;
    entry->rigged = !m.skeleton.empty();
    if (entry->rigged) {
      entry->rig.build(m);
    } else {
      entry->cache.build(m);
    }
    models_.push_back(std::move(entry));
  }
  // An order is kept only while it still indexes its model's views.
  for (auto it = viewOrder_.begin(); it != viewOrder_.end();) {
    auto m = modelIndex_.find(it->second.modelId);
    const bool fits = m != modelIndex_.end() && models_[m->second]->rigged &&
                      models_[m->second]->rig.viewIds().size() == it->second.views.size();
    it = fits ? std::next(it) : viewOrder_.erase(it);
  }
}

const EvaluatedFrame& FrameEvaluator::evaluate(const Scene& scene, const Timeline& timeline, double frame) {
  return run(scene, timeline, frame, true);
}

const EvaluatedFrame& FrameEvaluator::evaluateAside(const Scene& scene, const Timeline& timeline, double frame) {
  return run(scene, timeline, frame, false);
}

const EvaluatedFrame& FrameEvaluator::run(const Scene& scene, const Timeline& timeline, double frame,
                                           bool remember) {
  const Scene animated = sceneAtFrame(scene, timeline, frame);
  const CameraView view = cameraView(animated.camera);

  // Poses first (cheap), so the drawing can be built back to front in one pass.
  std::size_t posed = 0;
  posedModel_.clear();
  posedInstance_.clear();
  for (std::size_t i = 0; i < animated.instances.size(); ++i) {
    const Instance& instance = animated.instances[i];
    auto m = modelIndex_.find(instance.modelId);
    if (m == modelIndex_.end()) continue;
    const ProjectedPoint origin = project(view, instance.position);
    if (!origin.inFront) continue;
    const ViewAngles angles = viewAngles(instance, animated.camera);
    if (posed == posed_.size()) posed_.emplace_back();
    InstancePose& pose = posed_[posed++];
    pose.instanceId = instance.id;
    pose.coords = instanceCoords(models_[m->second]->channels, instance, angles);
    pose.depth = origin.depth;
    pose.placement = {origin.picture, origin.scale, angles.roll, origin.depth};
    posedModel_.push_back(m->second);
    posedInstance_.push_back(i);
  }
  order_.resize(posed);
  for (std::size_t k = 0; k < posed; ++k) order_[k] = k;
  // Deepest first; equal depths keep the scene's order.
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return posed_[a].depth > posed_[b].depth; });

  // Strokes kept from earlier frames come back as far as this frame may need them.
  std::size_t bound = 0;
  for (std::size_t k = 0; k < posed; ++k) {
    const ModelEntry& model = *models_[posedModel_[k]];
    bound += model.rigged ? model.rig.curveCount() : model.cache.curveCount();
  }
  while (frame_.drawing.size() < bound && !spare_.empty()) {
    frame_.drawing.push_back(std::move(spare_.back()));
    spare_.pop_back();
  }
  frame_.poses.resize(posed);
  std::size_t strokes = 0;
  for (std::size_t k = 0; k < posed; ++k) {
    InstancePose& pose = frame_.poses[k];
    std::swap(pose, posed_[order_[k]]);  // each scene-order pose moves exactly once
    ModelEntry& model = *models_[posedModel_[order_[k]]];
    const Instance& instance = animated.instances[posedInstance_[order_[k]]];
    const GroupAngles& angles = instance.groupAngles;
    pose.firstStroke = strokes;
    pose.partOrder.clear();
    if (model.rigged) {
      // The previous order only from a neighbouring frame (or this one again) of the same model.
      auto last = viewOrder_.find(instance.id);
      const bool follows = last != viewOrder_.end() && last->second.modelId == instance.modelId &&
                           std::abs(frame - last->second.frame) <= 1;
      std::vector<std::size_t>& views = remember ? viewOrder_[instance.id].views : asideOrder_;
      if (!remember) asideOrder_.clear();
      if (follows && !remember) asideOrder_ = last->second.views;
      if (!follows && remember) views.clear();
      pose.strokeCount = model.rig.evaluateInto(instance, animated.camera, frame, views, frame_.drawing, strokes);
      if (remember) {
        LastOrder& kept = viewOrder_[instance.id];
        kept.modelId = instance.modelId;
        kept.frame = frame;
      }
      namesOf(model.rig, pose.partOrder);
    } else if (turnsAGroup(model.groups, angles)) {
      // The hierarchy is posed on the in-between in the model's own px, before roll and
      // projection (the anchors are drawn there).
      pose.strokeCount = model.cache.evaluateInto(pose.coords, DrawingTransform{}, frame_.drawing, strokes);
      const std::span<Stroke> mine(frame_.drawing.data() + strokes, pose.strokeCount);
      poseDrawing(mine, model.groups, angles);
      placeStrokes(mine, drawingTransform(pose.placement));
    } else {
      pose.strokeCount = model.cache.evaluateInto(pose.coords, drawingTransform(pose.placement), frame_.drawing, strokes);
    }
    strokes += pose.strokeCount;
  }
  for (std::size_t k = strokes; k < frame_.drawing.size(); ++k) spare_.push_back(std::move(frame_.drawing[k]));
  frame_.drawing.resize(strokes);
  return frame_;
}

}  // namespace ink
