#pragma once
// Levels of detail (dissertation 8.4.1, 8.5) by the order strokes are emitted in, with no
// change to the renderer. A foliage element's SILHOUETTE is its closed filled curves; drawn
// "outline only" (fill off, width doubled, since the fill covers the inner half; an open line,
// as an unfilled closed stroke cuts holes in the fills around it) and later
// "interior only" (the fill, width 0), the interiors cover every outline inside the union, so
// only the union's outline shows:
// - GlobalOutline: every branch back to front, then all foliage outlines, then all interiors
//   (the "cartoon-ish" tree, fig. 8.9);
// - BranchOutlines: the same per local foliage, the elements sharing their ancestor at the
//   foliage order, emitted (outlines, then interiors) after the frontmost of them (the
//   "savannah" tree, fig. 8.12);
// - EveryElement: each element whole after its branch, back to front (Listing 8.1).
// At the two outline levels an element's open curves (leaf marks) are left out; an element with
// no silhouette is drawn whole at every level (it has no outline to merge).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/tree/branch.hpp"
#include "core/tree/branch_drawing.hpp"
#include "core/tree/tree_spec.hpp"

namespace ink {

/// Per branch, the index of the branch its local foliage is named by: its farthest ancestor
/// (itself included) along a path of branches of order >= foliageOrder.
void localFoliage(const TreeSkeleton& tree, int foliageOrder, std::vector<std::uint32_t>& group);

/// True for a curve of a foliage element's silhouette: closed and filled.
bool inSilhouette(const Stroke& s);

/// Writes the drawn branches in `order` (back to front; those not drawn are passed over) and
/// their foliage per `detail` into out[at ..] (grown as needed; strokes there are reused, the
/// branches' own are swapped out); returns how many strokes. `group` as localFoliage gives it.
class FoliageEmitter {
 public:
  std::size_t emit(std::vector<DrawnBranch>& branches, const std::vector<std::size_t>& order,
                   const std::vector<std::uint32_t>& group, FoliageDetail detail, std::vector<Stroke>& out,
                   std::size_t at);

 private:
  std::vector<std::uint32_t> last_, start_, members_;  // per group: its frontmost position, its members
};

}  // namespace ink
