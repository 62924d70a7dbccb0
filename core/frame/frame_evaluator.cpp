#include "core/frame/frame_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <span>
#include <unordered_set>

#include "core/anim/drawing_reshape.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/anim/view_angles.hpp"
#include "core/group/group_property.hpp"

namespace ink {

namespace {

// The rigged instance's views as drawn, by id ("" = its unbound curves), into `out`.
void namesOf(const RiggedModel& rig, std::vector<std::string>& out) {
  const std::vector<std::size_t>& drawn = rig.drawnOrder();
  out.resize(drawn.size());
  for (std::size_t k = 0; k < drawn.size(); ++k) out[k] = rig.viewIds()[drawn[k]];
}

// Level 3 as the levels below see it: the model's hierarchy turned by the instance's angles,
// in the model's own px (the anchors are drawn there), before placing.
class GroupTurns final : public DrawingReshape {
 public:
  GroupTurns(const std::vector<PointGroup>& groups, const GroupAngles& angles) : groups_(groups), angles_(angles) {}
  void apply(std::span<Stroke> drawing) const override { turnGroups(drawing, groups_, angles_); }

 private:
  const std::vector<PointGroup>& groups_;
  const GroupAngles& angles_;
};

}  // namespace

void FrameEvaluator::setModels(const std::vector<DocumentModel>& models) {
  models_.clear();
  modelIndex_.clear();
  std::unordered_set<std::string_view> gasComponents;  // drawn whole by the phenomena, rigged or not
  for (const DocumentModel& m : models)
    if (m.gas.isGas)
      for (const auto* list : {&m.gas.components, &m.gas.speedlines, &m.gas.afterPhysics})
        gasComponents.insert(list->begin(), list->end());
  for (const DocumentModel& m : models) {
    if (!modelIndex_.emplace(m.id, models_.size()).second) continue;  // first model with an id wins
    auto entry = std::make_unique<ModelEntry>();
    entry->channels = m.channels;
    entry->groups = m.groups;
    entry->tree = m.tree.isTree;
    entry->gas = m.gas.isGas && !entry->tree;
    entry->rigged = !m.skeleton.empty() && !entry->tree && !entry->gas;
    if (entry->rigged) entry->rig.build(m, m.skeleton);
    // A repository element is drawn whole by the trees, rigged or not.
    if (!entry->tree && (!entry->rigged || m.treeRole != TreeRole::None || gasComponents.count(m.id)))
      entry->cache.build(m);
    models_.push_back(std::move(entry));
  }
  // An order is kept only while it still indexes its model's views.
  for (auto it = viewOrder_.begin(); it != viewOrder_.end();) {
    auto m = modelIndex_.find(it->second.modelId);
    const bool fits = m != modelIndex_.end() && models_[m->second]->rigged &&
                      models_[m->second]->rig.viewIds().size() == it->second.views.size();
    it = fits ? std::next(it) : viewOrder_.erase(it);
  }
  setTrees(models);
  setGas(models);
  setApprox(models);
}

const EvaluatedFrame& FrameEvaluator::evaluate(const Scene& scene, const Timeline& timeline, double frame) {
  return run(scene, timeline, frame, true);
}

const EvaluatedFrame& FrameEvaluator::evaluateAside(const Scene& scene, const Timeline& timeline, double frame) {
  return run(scene, timeline, frame, false);
}

const EvaluatedFrame& FrameEvaluator::run(const Scene& scene, const Timeline& timeline, double frame,
                                           bool remember) {
  sceneAtFrameInto(scene, timeline, frame, animated_);
  const Scene& animated = animated_;
  const CameraView view = cameraView(animated.camera);

  // What each instance looks like first (cheap), so the drawing can be built back to front in
  // one pass.
  std::size_t seen = 0;
  seenModel_.clear();
  seenInstance_.clear();
  for (std::size_t i = 0; i < animated.instances.size(); ++i) {
    const Instance& instance = animated.instances[i];
    auto m = modelIndex_.find(instance.modelId);
    if (m == modelIndex_.end()) continue;
    const ProjectedPoint origin = project(view, instance.position);
    if (!origin.inFront) continue;
    const ViewAngles angles = viewAngles(instance, animated.camera);
    if (seen == seen_.size()) seen_.emplace_back();
    EvaluatedInstance& one = seen_[seen++];
    one.instanceId = instance.id;
    one.particles = 0;
    if (models_[m->second]->tree) {
      one.coords.clear();  // a tree's branches have view angles of their own
    } else {
      instanceCoordsInto(models_[m->second]->channels, instance, angles, one.coords);
    }
    one.depth = origin.depth;
    one.placement = {origin.picture, origin.scale, angles.roll, origin.depth};
    seenModel_.push_back(m->second);
    seenInstance_.push_back(i);
  }
  order_.resize(seen);
  for (std::size_t k = 0; k < seen; ++k) order_[k] = k;
  // Deepest first; equal depths keep the scene's order.
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return seen_[a].depth > seen_[b].depth; });

  // Strokes kept from earlier frames come back as far as this frame may need them.
  std::size_t bound = 0;
  for (std::size_t k = 0; k < seen; ++k) {
    const ModelEntry& model = *models_[seenModel_[k]];
    if (model.tree) {
      bound += trees_.at(animated.instances[seenInstance_[k]].modelId)->lastStrokes;
    } else if (model.gas) {
      bound += gas_.at(animated.instances[seenInstance_[k]].modelId)->lastStrokes;
    } else {
      bound += model.rigged ? model.rig.curveCount() : model.cache.curveCount();
      if (model.approx) bound += model.approx->paint.strokeCount();
    }
  }
  frame_.drawing.reserve(bound);  // growing it moves every stroke: once, not as strokes come back
  while (frame_.drawing.size() < bound && !spare_.empty()) {
    frame_.drawing.push_back(std::move(spare_.back()));
    spare_.pop_back();
  }
  // A stroke that held paint on an approximate 3D object may be any writer's slot this frame:
  // its dabs must not outlive it (their memory is kept for the next paint).
  for (Stroke& s : frame_.drawing)
    if (!s.paintDabs.empty()) s.paintDabs.clear();
  frame_.instances.resize(seen);
  std::size_t strokes = 0;
  for (std::size_t k = 0; k < seen; ++k) {
    EvaluatedInstance& one = frame_.instances[k];
    std::swap(one, seen_[order_[k]]);  // each scene-order entry moves exactly once
    ModelEntry& model = *models_[seenModel_[order_[k]]];
    const Instance& instance = animated.instances[seenInstance_[order_[k]]];
    groupAnglesOf(instance.values, angles_);
    const GroupTurns turns(model.groups, angles_);
    const DrawingReshape* reshape = turnsAGroup(model.groups, angles_) ? &turns : nullptr;
    one.firstStroke = strokes;
    one.partOrder.clear();
    if (model.gas) {
      // The first phenomenon of a run of them draws the whole block; the others count none.
      one.strokeCount = 0;
      if (k == 0 || !models_[seenModel_[order_[k - 1]]]->gas) {
        std::size_t last = k + 1;
        while (last < seen && models_[seenModel_[order_[last]]]->gas) ++last;
        const double seconds = frame / double(timeline.fps > 0 ? timeline.fps : 24);
        one.strokeCount = drawGasBlock(k, last, animated, seconds, strokes);
      }
    } else if (model.tree) {
      one.strokeCount = drawTree(instance, animated.camera, timeline, frame, remember, strokes);
    } else if (model.rigged) {
      // The previous order only from a neighbouring frame (or this one again) of the same model.
      auto last = viewOrder_.find(instance.id);
      const bool follows = last != viewOrder_.end() && last->second.modelId == instance.modelId &&
                           std::abs(frame - last->second.frame) <= 1;
      std::vector<std::size_t>& views = remember ? viewOrder_[instance.id].views : asideOrder_;
      if (!remember) asideOrder_.clear();
      if (follows && !remember) asideOrder_ = last->second.views;
      if (!follows && remember) views.clear();
      one.strokeCount =
          model.rig.evaluateInto(instance, animated.camera, frame, views, frame_.drawing, strokes, reshape);
      if (remember) {
        LastOrder& kept = viewOrder_[instance.id];
        kept.modelId = instance.modelId;
        kept.frame = frame;
      }
      namesOf(model.rig, one.partOrder);
    } else if (reshape) {
      one.strokeCount = model.cache.evaluateInto(one.coords, DrawingTransform{}, frame_.drawing, strokes);
      const std::span<Stroke> mine(frame_.drawing.data() + strokes, one.strokeCount);
      reshape->apply(mine);
      placeStrokes(mine, drawingTransform(one.placement));
    } else {
      one.strokeCount = model.cache.evaluateInto(one.coords, drawingTransform(one.placement), frame_.drawing, strokes);
    }
    if (model.approx && !model.rigged && !model.tree && !model.gas)
      one.strokeCount += drawPaint(*model.approx, model, one, strokes, one.strokeCount);
    strokes += one.strokeCount;
  }
  for (std::size_t k = strokes; k < frame_.drawing.size(); ++k) spare_.push_back(std::move(frame_.drawing[k]));
  frame_.drawing.resize(strokes);
  return frame_;
}

EvaluatedFrame evaluateFrame(const std::vector<DocumentModel>& models, const Scene& scene, const Timeline& timeline,
                             double frame) {
  FrameEvaluator evaluator;
  evaluator.setModels(models);
  return evaluator.evaluate(scene, timeline, frame);
}

}  // namespace ink
