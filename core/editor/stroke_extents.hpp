#pragma once
// Where each stroke of the target drawing reaches, kept between pointer events so that hit
// tests (tap, eraser, oversketch) look only at strokes near the pen instead of measuring every
// stroke of a big document on every event.
//
// The extents are keyed by the history revision and the drawing they were measured for: any
// change that does not report itself (see replaced/applied) bumps the revision, so a stale
// extent is never used; it is measured again, lazily, on the next query.
#include <cstdint>
#include <vector>

#include "core/doc/drawing_ref.hpp"
#include "core/doc/edit.hpp"
#include "core/geom/box.hpp"

namespace ink {

struct StrokeExtent {
  Box box;              // the centre line's control points, grown by half the widest width
  double maxWidth = 0;  // the stroke's widest width
};

StrokeExtent extentOf(const Stroke& s);

class StrokeExtents {
 public:
  /// The extents of `strokes` (index for index), measured again unless they were made for this
  /// very drawing at this revision.
  const std::vector<StrokeExtent>& of(const std::vector<Stroke>& strokes, std::uint64_t revision,
                                      const DrawingRef& target);
  /// Whether the extents are those of `target` at `revision`.
  bool validFor(std::uint64_t revision, const DrawingRef& target) const;

  /// The stroke at `index` was replaced in place by `count` strokes (now strokes[index ..]).
  void replaced(const std::vector<Stroke>& strokes, std::size_t index, std::size_t count);
  /// `e` was applied to its drawing (or reverted, when `reverted`) as applyEdit/revertEdit do.
  /// Followed only when `e` changes nothing but these strokes (same drawing, no model steps
  /// that could touch it); otherwise the extents are forgotten.
  void applied(const Edit& e, bool reverted);
  /// The changes reported since brought `target` from revision `from` to `to`: the extents stay
  /// valid if they were those of `target` at `from`.
  void advance(const DrawingRef& target, std::uint64_t from, std::uint64_t to);
  /// Forgets everything (the next query measures again).
  void clear();

 private:
  std::vector<StrokeExtent> extents_;
  std::uint64_t revision_ = 0;  // 0: never valid (revisions start at 1)
  DrawingRef target_;
  const std::vector<Stroke>* drawing_ = nullptr;
};

}  // namespace ink
