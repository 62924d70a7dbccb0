#pragma once
// The frame drawn around a selection: its box, 8 scale handles, a rotation handle above the top
// edge and the pivot; which part of it the pointer is on; and the transform a drag of that part
// makes. Corner handles scale uniformly about the pivot, edge handles scale one axis, the
// rotation handle rotates about the pivot, the inside moves.
#include <array>
#include <optional>
#include <vector>

#include "core/doc/document.hpp"
#include "core/geom/affine.hpp"
#include "core/geom/box.hpp"
#include "core/render/overlay.hpp"

namespace ink {

/// Distance of the rotation handle above the top edge, CSS px.
inline constexpr double kRotateHandleCss = 24.0;
/// How near (CSS px) the pointer must be to grab a handle.
inline constexpr double kHandleReachCss = 8.0;

struct SelectionFrame {
  Box box;                       // scene px, tight around the selected curves
  std::array<Vec2, 8> handles;   // clockwise from the top-left corner (y grows downwards)
  Vec2 rotateHandle{0, 0};
  Vec2 pivot{0, 0};
};

enum class FramePart { None, Inside, Pivot, Rotate, Scale };

struct FrameHit {
  FramePart part = FramePart::None;
  int handle = -1;  // 0..7 for Scale
};

/// The frame of the strokes at `indices`; none if they have no geometry.
std::optional<SelectionFrame> selectionFrame(const std::vector<Stroke>& strokes, const std::vector<std::size_t>& indices,
                                             std::optional<Vec2> pivot, double cssToScene);
FrameHit frameHit(const SelectionFrame& f, Vec2 q, double cssToScene);
/// The transform of dragging `hit` from `from` to `to` (scene px) with the frame as it was at
/// the start of the drag.
Affine dragTransform(const SelectionFrame& f, FrameHit hit, Vec2 from, Vec2 to);
/// Box, handles, rotation handle and pivot as overlay shapes.
void drawFrame(const SelectionFrame& f, Overlay& out);

}  // namespace ink
