#include "core/face/viewpoint_transfer.hpp"

namespace ink {

ViewpointTransfer::ViewpointTransfer(ExpressionMethod method, std::span<const Vec2> neutral, std::span<const Vec2> hint,
                                     const Neighbourhoods* around)
    : method_(method), neutral_(neutral.begin(), neutral.end()), hint_(hint.begin(), hint.end()) {
  hint_.resize(neutral_.size(), neutral_.empty() ? Vec2{0} : neutral_.back());
  frame0_ = partFrame(neutral_);
  frameK_ = partFrame(hint_);
  viewScale_ = partScale(neutral_, frame0_, hint_, frameK_);
  if (method_ == ExpressionMethod::Robust) linear_ = around ? around->maps(hint_) : Neighbourhoods(neutral_).maps(hint_);
}

Vec2 ViewpointTransfer::scaleTo(std::span<const Vec2> to, const PartFrame& toFrame) const {
  return partScale(neutral_, frame0_, to, toFrame);
}

DiagonalMap ViewpointTransfer::viewpointMatrix(std::size_t i) const {
  return ratioMap(neutral_[i] - frame0_.origin, hint_[i] - frameK_.origin, frame0_.nearZero, viewScale_);
}

DiagonalMap ViewpointTransfer::emotionMatrix(std::size_t i, Vec2 emotionalLocal, Vec2 emotionScale) const {
  return ratioMap(neutral_[i] - frame0_.origin, emotionalLocal, frame0_.nearZero, emotionScale);
}

std::vector<Vec2> ViewpointTransfer::carry(std::span<const Vec2> emotional) const {
  const std::size_t n = neutral_.size();
  std::vector<Vec2> out(n);
  if (emotional.size() != n) return hint_;
  if (method_ == ExpressionMethod::Robust) {
    for (std::size_t i = 0; i < n; ++i) out[i] = hint_[i] + linear_[i](emotional[i] - neutral_[i]);
    return out;
  }
  // The emotional version in the vp0 neutral's frame: the emotion moves points of that frame
  // (a smile that lifts the whole mouth lifts it at vpk too).
  const Vec2 emotionScale = partScale(neutral_, frame0_, emotional, PartFrame{frame0_.origin, frame0_.nearZero});
  for (std::size_t i = 0; i < n; ++i) {
    const DiagonalMap m = compose(viewpointMatrix(i), emotionMatrix(i, emotional[i] - frame0_.origin, emotionScale));
    out[i] = frameK_.origin + m(neutral_[i] - frame0_.origin);  // eq. 6.6
  }
  return out;
}

}  // namespace ink
