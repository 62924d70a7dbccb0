// The frame evaluation's trees (dissertation chapter 8): a tree model's skeleton grown once per
// change of its growth, the project's repository of branch and foliage models drawn from their
// in-between caches, and each tree instance's frame drawn by core/tree's pass with its keyed
// look (level of detail, wind) at the frame's time.
#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/anim/rotation.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/tree/tree_growth.hpp"
#include "core/tree/tree_look.hpp"

namespace ink {

void FrameEvaluator::setTrees(const std::vector<DocumentModel>& models) {
  repository_.branches.clear();
  repository_.foliage.clear();
  std::unordered_set<std::string_view> ids, treeIds;
  for (const DocumentModel& m : models) {
    if (!ids.insert(m.id).second) continue;  // the first model with an id wins, as for the caches
    if (m.tree.isTree) {
      treeIds.insert(m.id);
      continue;
    }
    if (m.treeRole == TreeRole::None) continue;
    const ModelEntry& e = *models_[modelIndex_.at(m.id)];
    const bool branch = m.treeRole == TreeRole::Branch;
    (branch ? repository_.branches : repository_.foliage).push_back(treeElement(m, e.cache.base(), branch));
  }
  for (auto it = trees_.begin(); it != trees_.end();)
    it = treeIds.count(it->first) ? std::next(it) : trees_.erase(it);
  ids.clear();
  for (const DocumentModel& m : models) {
    if (!m.tree.isTree || !ids.insert(m.id).second) continue;
    std::unique_ptr<TreeEntry>& t = trees_[m.id];
    if (!t) t = std::make_unique<TreeEntry>();
    if (!t->tried || !sameGrowth(t->spec, m.tree)) {
      auto grown = growTree(m.tree);
      t->tried = true;
      t->grown = grown.ok();
      t->skeleton = grown.valueOr(TreeSkeleton{});
      ++treesGrown_;
    }
    t->spec = m.tree;
    t->assignment = currentAssignment(m.tree, t->skeleton, repository_.branches.size(), repository_.foliage.size());
  }
}

std::size_t FrameEvaluator::drawTree(const Instance& instance, const Camera& camera, const Timeline& timeline,
                                     double frame, bool remember, std::size_t at) {
  TreeEntry& t = *trees_.at(instance.modelId);
  if (!t.grown) return 0;
  // The previous order only from a neighbouring frame (or this one again) of the same tree.
  auto last = treeOrder_.find(instance.id);
  const bool follows = last != treeOrder_.end() && last->second.modelId == instance.modelId &&
                       std::abs(frame - last->second.frame) <= 1 &&
                       last->second.views.size() == t.skeleton.branches.size();
  if (!remember) {
    asideTreeOrder_.clear();
    if (follows) asideTreeOrder_ = last->second.views;
  }
  std::vector<std::size_t>& order = remember ? treeOrder_[instance.id].views : asideTreeOrder_;
  if (!follows && remember) order.clear();

  TreeToDraw d;
  d.skeleton = &t.skeleton;
  d.assignment = &t.assignment;
  d.repository = &repository_;
  d.placement.position = instance.position;
  d.placement.orientation = rotationOf(instance.orientation);
  d.camera = camera;
  d.widths = t.spec.widths;
  d.foliageScale = t.spec.foliageScale;
  d.foliageOrder = t.spec.foliageOrder;
  d.look = treeLookOf(t.spec, instance.values);
  d.seed = t.spec.seed;
  d.seconds = frame / double(timeline.fps > 0 ? timeline.fps : 24);
  const std::size_t n = treeDrawing_.drawInto(d, order, frame_.drawing, at);
  if (remember) {
    LastOrder& kept = treeOrder_[instance.id];
    kept.modelId = instance.modelId;
    kept.frame = frame;
  }
  t.lastStrokes = std::max(t.lastStrokes, n);
  return n;
}

}  // namespace ink
