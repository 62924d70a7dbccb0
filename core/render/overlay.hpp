#pragma once
// What the editor wants drawn over the drawing (never part of the document): lasso, selection
// box and handles, eraser cursor, curve structure. Built by the editor, tessellated by
// core/render.
#include <vector>

#include "core/geom/vec2.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

struct OverlayLine {
  std::vector<Vec2> points;  // scene px
  bool closed = false;
  float widthPx = 1.0f;  // device-independent CSS px, constant on screen
  Rgba color{0.1f, 0.45f, 0.95f, 1.0f};
  bool dashed = false;
};

enum class HandleShape { Square, Circle, Diamond };

struct OverlayHandle {
  Vec2 at;              // scene px
  float sizePx = 9.0f;  // CSS px, constant on screen
  HandleShape shape = HandleShape::Square;
  Rgba color{0.1f, 0.45f, 0.95f, 1.0f};
};

/// A flat tint over the even-odd region of its rings (the paper outside camera view's field).
struct OverlayShade {
  std::vector<std::vector<Vec2>> rings;  // scene px
  Rgba color{0.5f, 0.5f, 0.5f, 0.5f};
};

struct Overlay {
  std::vector<OverlayShade> shades;  // under the lines and handles
  std::vector<OverlayLine> lines;
  std::vector<OverlayHandle> handles;
  void clear() {
    shades.clear();
    lines.clear();
    handles.clear();
  }
};

}  // namespace ink
