#include "core/render/range_allocator.hpp"

#include <cassert>
#include <iterator>

namespace ink {

void RangeAllocator::reset(std::uint32_t end) {
  end_ = end;
  free_ = 0;
  byFirst_.clear();
  bySize_.clear();
}

void RangeAllocator::addFree(std::uint32_t first, std::uint32_t count) {
  byFirst_.emplace(first, count);
  bySize_.emplace(count, first);
  free_ += count;
}

void RangeAllocator::removeFree(std::map<std::uint32_t, std::uint32_t>::iterator it) {
  bySize_.erase({it->second, it->first});
  free_ -= it->second;
  byFirst_.erase(it);
}

std::uint32_t RangeAllocator::allocate(std::uint32_t count) {
  if (count == 0) return end_;
  auto fit = bySize_.lower_bound({count, 0});
  if (fit == bySize_.end()) {
    const std::uint32_t first = end_;
    end_ += count;
    return first;
  }
  const auto [size, first] = *fit;
  removeFree(byFirst_.find(first));
  if (size > count) addFree(first + count, size - count);
  return first;
}

void RangeAllocator::release(std::uint32_t first, std::uint32_t count) {
  if (count == 0) return;
  assert(first + count <= end_);
  // Merge with the free ranges on either side.
  auto next = byFirst_.lower_bound(first);
  if (next != byFirst_.end() && next->first == first + count) {
    count += next->second;
    removeFree(next);
  }
  auto prev = byFirst_.lower_bound(first);
  if (prev != byFirst_.begin()) {
    --prev;
    if (prev->first + prev->second == first) {
      first = prev->first;
      count += prev->second;
      removeFree(prev);
    }
  }
  if (first + count == end_) end_ = first;
  else addFree(first, count);
}

}  // namespace ink
