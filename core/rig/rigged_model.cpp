#include "core/rig/rigged_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>

#include "core/rig/rigged_parts.hpp"

namespace ink {

struct RiggedModel::State : RiggedParts {
  std::vector<std::size_t> previous;
  bool partExtremes = false;  // some view is drawn from extremes of its own (partCoords)
};

RiggedModel::RiggedModel() : s_(std::make_unique<State>()) {}
RiggedModel::~RiggedModel() = default;
RiggedModel::RiggedModel(RiggedModel&&) noexcept = default;
RiggedModel& RiggedModel::operator=(RiggedModel&&) noexcept = default;

void RiggedModel::build(const Model& model, const Skeleton& skeleton) {
  buildParts(model, skeleton, *s_);
  s_->previous.clear();
  s_->partExtremes = std::any_of(s_->views.begin(), s_->views.end(), [](const RiggedView& v) { return v.own; });
}

bool RiggedModel::rigged() const { return !s_->skeleton.empty(); }
std::size_t RiggedModel::curveCount() const { return s_->curveCount; }
const std::vector<std::string>& RiggedModel::viewIds() const { return s_->ids; }
const std::vector<std::size_t>& RiggedModel::drawnOrder() const { return s_->drawn; }

void RiggedModel::partViews(const Instance& instance, const Camera& camera, std::vector<PartView>& out) {
  seeFrame(*s_, instance, camera);
  out.resize(s_->views.size());
  for (std::size_t v = 0; v < s_->views.size(); ++v) {
    const RiggedView& view = s_->views[v];
    out[v].partId = view.id;
    out[v].boneId = view.bone == kNoBone ? std::string() : s_->skeleton.bones[view.bone].id;
    out[v].coords = view.coords;
    out[v].depth = view.depth;
    out[v].place = view.place;
    out[v].drawnHead = view.drawnHead;
    view.cache.evaluate(view.coords, out[v].drawing);
  }
}

std::vector<ScreenBone> RiggedModel::screenBones(const Instance& instance, const Camera& camera) {
  seeFrame(*s_, instance, camera);
  std::vector<ScreenBone> out;
  for (std::size_t i = 0; i < s_->bones.size(); ++i) {
    const BoneView& b = s_->bones[i];
    out.push_back({s_->skeleton.bones[i].id, b.head.picture, b.tail.picture, b.depth, b.head.inFront && b.tail.inFront});
  }
  return out;
}

std::size_t RiggedModel::evaluateInto(const Instance& instance, const Camera& camera, double frame,
                                      std::vector<std::size_t>& order, std::vector<Stroke>& out, std::size_t at,
                                      const DrawingReshape* reshape) {
  State& s = *s_;
  seeFrame(s, instance, camera);
  if (out.size() < at) out.resize(at);

  if (s.skeletonAtRest && !s.partExtremes && !inFrontInRange(s, frame)) {
    // At rest the model is its level-1 self: the whole drawing, placed as one, in the nearest
    // extreme's order (which is also the order the hysteresis starts from). Not when a part has
    // extremes of its own: those are drawn by its bone at rest too, so the rest frame and a
    // frame posed by a hair show the same extremes.
    const std::size_t nearest = nearestWholeExtreme(s);
    if (nearest == kNoBone) {
      order.resize(s.views.size());
      std::iota(order.begin(), order.end(), std::size_t{0});
    } else {
      order = s.extremeOrder[nearest];
    }
    s.drawn = order;
    const DrawingTransform place = drawingTransform(s.placement);
    if (!reshape) return s.whole.evaluateInto(s.coords, place, out, at);
    const std::size_t n = s.whole.evaluateInto(s.coords, DrawingTransform{}, out, at);
    const std::span<Stroke> mine(out.data() + at, n);
    reshape->apply(mine);
    placeStrokes(mine, place);
    return n;
  }

  s.previous = order;
  orderViews(s, frame, s.previous, order);
  std::size_t n = 0;
  for (std::size_t v : s.drawn) {
    const RiggedView& view = s.views[v];
    if (!view.visible) continue;
    const bool weighted = view.second != kNoBone && !(s.bones[view.bone].atRest && s.bones[view.second].atRest);
    // The blend seeFrame found at view.coords (blendAt), not found again.
    const std::vector<ExtremeWeight>* shapes = view.cache.smooth() ? &view.shapes : nullptr;
    if (!weighted && !reshape) {
      n += view.cache.evaluateInto(view.blend, shapes, view.place, out, at + n);
      continue;
    }
    // The reshape works on the part in bind space, before its bones move it.
    const std::size_t k = view.cache.evaluateInto(view.blend, shapes, DrawingTransform{}, out, at + n);
    const std::span<Stroke> mine(out.data() + at + n, k);
    if (reshape) reshape->apply(mine);
    if (weighted) {
      placeWeighted(mine, s, view, secondTransform(s, view));
    } else {
      placeStrokes(mine, view.place);
    }
    n += k;
  }
  return n;
}

}  // namespace ink
