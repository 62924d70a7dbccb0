#pragma once
// Where scene px land on a render target of w x h device px showing a view: the clip-space
// transform every GL pass uses, and the scissor box of a brush stroke's bounds (brush passes
// touch only that box of their targets). Pure maths, so it is tested natively; the GL backend
// only hands the results to GL.
#include <optional>

#include "core/render/render_data.hpp"

namespace ink {

/// Scene px -> clip space: device = (R(rotation) * scene * zoom + pan) * dpr,
/// clip = device / size * 2 - 1, y flipped; as clip = matrix * scene + offset, the 2x2 matrix
/// column-major as GL's mat2 takes it (matrix[0], matrix[1] the first column).
struct ClipTransform {
  float matrix[4], offset[2];
  double devicePxPerScenePx;
};
ClipTransform clipTransform(const View& v, int w, int h);

/// A scissor box in GL's terms: x, y from the bottom-left corner, width and height, in px.
struct ScissorBox {
  int x = 0, y = 0, width = 0, height = 0;
};

/// The box of `lo`..`hi` (scene px) on a target of w x h px that shows the view at `scale` of
/// the frame's size: the axis-aligned bound of the turned box, one px of margin each side and
/// clamped to the target; none when it misses.
std::optional<ScissorBox> scissorOf(const float lo[2], const float hi[2], const View& v, int w, int h, double scale);

}  // namespace ink
