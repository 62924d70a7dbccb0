#include "core/render/drawing_changes.hpp"

#include <algorithm>

namespace ink {

void DrawingChanges::reset(std::uint64_t revision) {
  knownFrom_ = latest_ = revision;
  steps_.clear();
  stepRevision_.clear();
}

void DrawingChanges::add(std::uint64_t revision, std::span<const DrawingStep> steps) {
  if (revision <= latest_ || steps.size() > kMaxSteps) return reset(revision);
  steps_.insert(steps_.end(), steps.begin(), steps.end());
  stepRevision_.insert(stepRevision_.end(), steps.size(), revision);
  latest_ = revision;
  if (steps_.size() <= kMaxSteps) return;
  // Forget the oldest views' steps, whole views at a time, down to half.
  std::size_t drop = steps_.size() - kMaxSteps / 2;
  const std::uint64_t last = stepRevision_[drop - 1];
  while (drop < steps_.size() && stepRevision_[drop] == last) ++drop;
  knownFrom_ = last;
  steps_.erase(steps_.begin(), steps_.begin() + std::ptrdiff_t(drop));
  stepRevision_.erase(stepRevision_.begin(), stepRevision_.begin() + std::ptrdiff_t(drop));
}

std::optional<std::span<const DrawingStep>> DrawingChanges::since(std::uint64_t revision) const {
  if (revision < knownFrom_ || revision > latest_) return std::nullopt;
  const auto first = std::upper_bound(stepRevision_.begin(), stepRevision_.end(), revision) - stepRevision_.begin();
  return std::span<const DrawingStep>(steps_).subspan(std::size_t(first));
}

}  // namespace ink
