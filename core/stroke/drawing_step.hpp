#pragma once
// How one step changed a drawing's strokes, by position only, as applyEdit takes it: the strokes
// at `removed` are taken out (positions in the order before the step, ascending, taken back to
// front), then strokes are put in at `added` (positions in the order after it, ascending, put in
// front to back). A stroke changed in place is removed and added at its position. Caches that
// keep something per stroke (render data, say) follow the steps instead of looking at every
// stroke again.
#include <cstdint>
#include <vector>

namespace ink {

struct DrawingStep {
  std::vector<std::uint32_t> removed;
  std::vector<std::uint32_t> added;
  bool operator==(const DrawingStep&) const = default;
};

/// The step that replaces the stroke at `index` by `count` strokes there.
inline DrawingStep replacedAt(std::uint32_t index, std::uint32_t count) {
  DrawingStep s;
  s.removed = {index};
  for (std::uint32_t k = 0; k < count; ++k) s.added.push_back(index + k);
  return s;
}

}  // namespace ink
