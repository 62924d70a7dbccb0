#pragma once
// How big a GPU buffer to keep for a mesh of `needed` elements. It grows by half again so that
// pen-ups do not reallocate every time, and it shrinks when the mesh has become far smaller than
// the buffer (the paper switched from a 10,000-stroke sketch, 30 MB of vertices, to a 200-curve
// in-between): the buffer would otherwise hold that memory for as long as the page lives. A
// shrink costs no extra upload: a mesh that different is sent whole anyway.
#include <cstddef>

namespace ink {

struct BufferCapacity {
  std::size_t capacity = 0;  // elements the GPU buffer holds (0: none allocated yet)
  bool reallocate = false;   // the buffer must be allocated anew (its contents are lost)
};

/// The capacity to keep for `needed` elements given the current `capacity`; `minimum` is the
/// smallest buffer worth allocating.
constexpr BufferCapacity bufferCapacityFor(std::size_t needed, std::size_t capacity, std::size_t minimum) {
  const std::size_t roomy = needed + needed / 2 > minimum ? needed + needed / 2 : minimum;
  if (needed > capacity) return {roomy, true};
  // Shrink only when a quarter would still hold it and the buffer is worth shrinking: a mesh
  // that varies around one size keeps its buffer.
  if (capacity > minimum && needed < capacity / 4 && roomy < capacity) return {roomy, true};
  return {capacity, false};
}

}  // namespace ink
