#pragma once
// Ranges of an array handed out and taken back, for the vertices of the document mesh: each
// stroke's vertices live in a range of their own, so changing one stroke rewrites that range
// (or takes a new one) and nothing else moves. Freed ranges merge with free neighbours and are
// handed out again best fit first; a range freed at the top lowers the array's end.
#include <cstdint>
#include <map>
#include <set>
#include <utility>

namespace ink {

class RangeAllocator {
 public:
  /// Everything below `end` in use, nothing free.
  void reset(std::uint32_t end = 0);
  /// The first element of `count` consecutive free elements (the smallest free range that
  /// holds them, else at the end, which then grows). 0 elements: returns the end, taking nothing.
  std::uint32_t allocate(std::uint32_t count);
  /// Gives back [first, first + count), which must be in use.
  void release(std::uint32_t first, std::uint32_t count);
  /// One past the highest element in use (the array's size).
  std::uint32_t end() const { return end_; }
  /// Elements below the end that are free.
  std::uint32_t freeCount() const { return free_; }

 private:
  void addFree(std::uint32_t first, std::uint32_t count);
  void removeFree(std::map<std::uint32_t, std::uint32_t>::iterator it);

  std::uint32_t end_ = 0, free_ = 0;
  std::map<std::uint32_t, std::uint32_t> byFirst_;           // free ranges: first -> count
  std::set<std::pair<std::uint32_t, std::uint32_t>> bySize_;  // the same as (count, first)
};

}  // namespace ink
