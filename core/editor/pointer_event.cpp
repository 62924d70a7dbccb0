#include "core/editor/pointer_event.hpp"

#include <algorithm>
#include <cmath>

#include "core/editor/editor.hpp"
#include "core/editor/pen_tilt.hpp"
#include "core/render/view_transform.hpp"

namespace ink {

namespace {
float clampedOr(double v, double lo, double hi, double fallback) {
  return float(std::isfinite(v) ? std::clamp(v, lo, hi) : fallback);
}
}  // namespace

PointerEvent decodePointer(const double* r, const View& view) {
  using namespace pointer_record;
  PointerEvent e;
  e.phase = std::isfinite(r[Phase]) ? int(r[Phase]) : -1;
  int device = std::isfinite(r[DeviceKind]) ? int(r[DeviceKind]) : 0;
  e.device = device == 1 ? Device::Pen : device == 2 ? Device::Touch : Device::Mouse;
  int flags = std::isfinite(r[Flags]) && std::abs(r[Flags]) < 1e6 ? int(r[Flags]) : 0;
  e.eraserEnd = (flags & kFlagEraserEnd) != 0;
  e.plainStroke = (flags & kFlagPlainStroke) != 0;
  e.css = {r[X], r[Y]};
  e.scene = screenToScene(e.css, view);
  bool finite = std::isfinite(e.scene.x) && std::isfinite(e.scene.y);
  e.absurd = finite && (std::abs(e.scene.x) > kMaxSceneCoordinate ||
                        std::abs(e.scene.y) > kMaxSceneCoordinate);
  e.positionOk = finite && !e.absurd;
  e.pressure = clampedOr(r[Pressure], 0.0, 1.0, 0.5);
  const Tilt tilt = tiltInScene({clampedOr(r[TiltX], -90.0, 90.0, 0.0), clampedOr(r[TiltY], -90.0, 90.0, 0.0)},
                                 turnOf(view));
  e.tiltX = tilt.x;
  e.tiltY = tilt.y;
  e.timeOk = std::isfinite(r[TimeMs]);
  e.timeMs = e.timeOk ? r[TimeMs] : 0.0;
  return e;
}

}  // namespace ink
