#pragma once
// One frame of a tree (dissertation 8.4, Listing 8.1): the skeleton swayed by the wind, every
// branch seen by the camera and ordered back to front (with hysteresis), each branch drawn
// with its assigned drawing's in-between at its view angles (DrawBranch up to the connection,
// core/tree/branch_drawing.hpp), every child joined to its parent, the bodies redrawn from the
// joined sides, then the branches and their foliage emitted back to front per the level of
// detail (core/tree/foliage_detail.hpp). Without a branch drawing in the repository the
// branches are sticks. Strokes land in picture px, as a model instance's do.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/anim/scene.hpp"
#include "core/rig/depth_order.hpp"
#include "core/stroke/stroke.hpp"
#include "core/tree/branch_drawing.hpp"
#include "core/tree/branch_widths.hpp"
#include "core/tree/foliage_detail.hpp"
#include "core/tree/tree_assignment.hpp"
#include "core/tree/tree_look.hpp"
#include "core/tree/tree_repository.hpp"
#include "core/tree/tree_view.hpp"

namespace ink {

/// Everything one frame of a tree is drawn from (the pointers must outlive the call).
struct TreeToDraw {
  const TreeSkeleton* skeleton = nullptr;
  /// Per branch its drawings; branches beyond its size, or naming an element the repository
  /// lacks, are drawn as sticks and bare.
  const TreeAssignment* assignment = nullptr;
  const TreeRepository* repository = nullptr;
  TreePlacement placement;
  Camera camera;
  AgeWidths widths;
  double foliageScale = 1;  // foliage height in branch lengths
  int foliageOrder = 2;
  TreeLook look;            // level of detail and wind at this frame
  std::uint64_t seed = 1;   // the wind's phases
  double seconds = 0;       // the frame's time (frame / fps)
  double hysteresis = kDepthHysteresis;
};

class TreeDrawing {
 public:
  /// Draws the tree into out[at ..] (grown as needed, never shrunk; the strokes there are
  /// overwritten, their memory reused); returns how many strokes. `order` holds on entry last
  /// frame's back-to-front order of the branches (empty: none) and on exit this frame's.
  std::size_t drawInto(const TreeToDraw& tree, std::vector<std::size_t>& order, std::vector<Stroke>& out,
                       std::size_t at);
  /// The branches as the last drawInto placed them (their strokes already handed out), by index.
  const std::vector<DrawnBranch>& branches() const { return branches_; }
  /// The branches as the camera saw them at the last drawInto (after the wind).
  const std::vector<BranchInView>& seen() const { return seen_; }

 private:
  void connect(const TreeSkeleton& tree);
  TreeSkeleton swayed_;
  std::vector<BranchInView> seen_;
  std::vector<std::size_t> previous_;
  std::vector<DrawnBranch> branches_;
  std::vector<std::uint32_t> group_, childStart_, children_;
  std::vector<BranchSides*> joined_;
  std::vector<double> coords_;
  std::vector<double> ageWidths_;  // w_age by age, this frame
  FoliageEmitter emitter_;
};

}  // namespace ink
