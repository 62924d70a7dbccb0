#include "core/render/drawing_view.hpp"

#include <cassert>

namespace ink {

void StrokeRuns::add(std::span<const Stroke> run) {
  if (run.empty()) return;
  assert(count_ < kMaxRuns);
  runs_[count_++] = run;
  size_ += run.size();
}

const Stroke& StrokeRuns::operator[](std::size_t i) const {
  assert(i < size_);
  std::size_t r = 0;
  while (i >= runs_[r].size()) i -= runs_[r++].size();
  return runs_[r][i];
}

}  // namespace ink
