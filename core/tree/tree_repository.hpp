#pragma once
// The animator's repository of branches and foliage (dissertation 8.3.2) as a tree is drawn
// from it: each element an ordinary 2.5D model's in-between cache, with where its yaw and pitch
// channels are (the view angles of a branch pick its in-between) and, for a branch, its
// anatomy. The caches belong to the caller (the frame evaluation's per-model caches).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/anim/view_angles.hpp"
#include "core/model/inbetween_cache.hpp"
#include "core/model/model.hpp"
#include "core/tree/branch_anatomy.hpp"

namespace ink {

struct TreeElement {
  const InbetweenCache* cache = nullptr;
  std::vector<double> rest;  // every channel at its default (custom channels stay there)
  int yaw = -1, pitch = -1;  // channel indices, -1 when the model has none
  double pitchMin = -90, pitchMax = 90;
  BranchAnatomy anatomy;     // read from the front view (channel defaults); branches only
  /// The body's curve in the cache (InbetweenCache::curveIndex), or SIZE_MAX: its points are
  /// redrawn from the sides, so the in-between need not blend them.
  std::size_t body = SIZE_MAX;
  /// The element's channel coords seen at `angles` (yaw wrapped, pitch clamped to its channel).
  void coordsAt(const ViewAngles& angles, std::vector<double>& out) const;
};

/// The element of `model` drawn from `cache` (built from that model); `branch`: read its anatomy.
TreeElement treeElement(const Model& model, const InbetweenCache& cache, bool branch);

struct TreeRepository {
  std::vector<TreeElement> branches, foliage;  // in the project's model order
};

}  // namespace ink
