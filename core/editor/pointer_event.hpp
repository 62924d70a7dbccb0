#pragma once
// One pointer record of a batch, decoded and made safe: what a tool sees.
#include <cstddef>

#include "core/geom/vec2.hpp"
#include "core/render/render_data.hpp"
#include "core/render/view_transform.hpp"
#include "core/stroke/sample.hpp"

namespace ink {

/// Scene coordinates beyond this are refused: a stroke there cannot be fitted or drawn sanely.
inline constexpr double kMaxSceneCoordinate = 1e9;

struct PointerEvent {
  int phase = 0;  // pointer_record::Phase
  Device device = Device::Mouse;
  bool eraserEnd = false;
  bool plainStroke = false;  // Alt at pen-down: draw without oversketch
  bool positionOk = false;  // finite and within kMaxSceneCoordinate
  bool absurd = false;      // finite but beyond kMaxSceneCoordinate
  Vec2 css{0, 0};           // canvas CSS px
  Vec2 scene{0, 0};         // scene px = R(-rotation) * (css - pan) / zoom
  float pressure = 0.5f;    // clamped to 0..1; non-finite becomes 0.5
  float tiltX = 0, tiltY = 0;  // degrees in the scene's frame (turned back by the view's rotation)
  double timeMs = 0;        // 0 when not finite (timeOk false); tools keep time monotonic
  bool timeOk = false;
};

/// Decodes record `r` (pointer_record::kSize doubles) through the view.
PointerEvent decodePointer(const double* r, const View& view);

inline Vec2 sceneToCss(Vec2 scene, const View& view) { return sceneToScreen(scene, view); }

}  // namespace ink
