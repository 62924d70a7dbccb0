#pragma once
// Carrying a part's emotional version from vp0 to vpk, given the part's control points (every
// curve of the part, refined to the common structure, concatenated in the part's curve order)
// in the neutral at vp0 and in the hint at vpk. Built once per (part, neutral, hint) and used
// for every emotion and degree.
#include <span>
#include <vector>

#include "core/face/expression_generation.hpp"
#include "core/face/local_linear_map.hpp"
#include "core/face/part_frame.hpp"
#include "core/face/ratio_map.hpp"

namespace ink {

class ViewpointTransfer {
 public:
  /// `around`: the robust form's neighbourhoods of `neutral` (shared by the hints of one
  /// neutral); null builds them here.
  ViewpointTransfer(ExpressionMethod method, std::span<const Vec2> neutral, std::span<const Vec2> hint,
                    const Neighbourhoods* around = nullptr);
  /// The emotional points at vpk from the same points at vp0 (sizes as the neutral's). Ratio:
  /// eq. 6.6, p = M[vpk] M[ej] p[en,vp0] in the part-local frames. Robust: p[en,vpk] + A (p[ej,vp0]
  /// - p[en,vp0]) with A the local linear map at the point.
  std::vector<Vec2> carry(std::span<const Vec2> emotional) const;

  /// The ratio form's matrices at point i (eqs. 6.1 and 6.2), in the part-local frames: M[vpk]
  /// sends the vp0 neutral's local point onto the hint's, M[ej] onto the emotional version's.
  DiagonalMap viewpointMatrix(std::size_t i) const;
  DiagonalMap emotionMatrix(std::size_t i, Vec2 emotionalLocal, Vec2 emotionScale) const;
  const PartFrame& neutralFrame() const { return frame0_; }
  const PartFrame& hintFrame() const { return frameK_; }
  /// The part's own scale neutral vp0 -> `to` per axis (what the ratios fall back to near zero).
  Vec2 scaleTo(std::span<const Vec2> to, const PartFrame& toFrame) const;

 private:
  ExpressionMethod method_;
  std::vector<Vec2> neutral_, hint_;
  PartFrame frame0_, frameK_;
  Vec2 viewScale_{1};
  std::vector<Linear2> linear_;  // robust: one per point
};

}  // namespace ink
