// The studio's pen and brush calls: the pen's settings (checked by brush_settings), the render
// quality of brush strokes, the dabs of a stroke shown, the eyedropper's colour of a stroke
// shown, and the project's brush tips.
#include <algorithm>
#include <cmath>

#include "core/brush/dab.hpp"
#include "core/editor/pointer_event.hpp"
#include "core/editor/select_tool.hpp"
#include "core/studio/studio.hpp"

namespace ink {

Result<> Studio::setBrushColour(double r, double g, double b, double a) {
  touch();
  return ink::setBrushColour(editor_.brush(), Rgba{float(r), float(g), float(b), float(a)});
}

Result<> Studio::setWidthRange(double minWidth, double maxWidth) {
  touch();
  return ink::setWidthRange(editor_.brush(), minWidth, maxWidth);
}

Result<> Studio::setPressure(bool enabled, double gamma) {
  touch();
  return ink::setPressure(editor_.brush(), enabled, gamma);
}

Result<> Studio::setPressureOpacity(bool on, double minOpacity) {
  touch();
  return ink::setPressureOpacity(editor_.brush(), on, minOpacity);
}

Result<> Studio::setStabiliser(double amount) {
  touch();
  return ink::setStabiliser(editor_.brush(), amount);
}

Result<> Studio::setTolerance(double scenePx) {
  touch();
  return ink::setTolerance(editor_.brush(), scenePx);
}

Result<> Studio::setFill(bool fillClosed, double r, double g, double b, double a) {
  touch();
  return ink::setFill(editor_.brush(), fillClosed, Rgba{float(r), float(g), float(b), float(a)});
}

Result<> Studio::setBrushStyle(const BrushStyleSetting& style) {
  touch();
  return ink::setBrushStyle(editor_.brush(), style, document().tips);
}

Result<> Studio::setBrushOpacity(double opacity) {
  touch();
  return ink::setBrushOpacity(editor_.brush(), opacity);
}

BrushStyleInfo Studio::brushStyle() const {
  const Brush& b = editor_.brush();
  const BrushStyleSetting s = brushStyleOf(b);
  return {s.kind, s.softness, s.spacing, s.flowRate, s.jitter, s.tipId, b.style.color.a, s.tiltTurns, s.tiltStretch};
}

Result<> Studio::setRenderQuality(std::string_view level) {
  Result<RenderQuality> q = renderQualityNamed(level);
  if (!q) return q.refusal();
  frames_.setQuality(q.value());
  quality_ = std::string(level);
  touch();
  return {};
}

std::vector<float> Studio::shownDabs(std::size_t i) {
  std::vector<float> out;
  const Stroke* s = shownStroke(i);
  if (!s || s->style.brush.kind == BrushKind::Solid) return out;
  std::vector<Dab> dabs;
  appendDabs(*s, dabs);
  out.reserve(dabs.size() * 6);
  for (const Dab& d : dabs) out.insert(out.end(), {d.x, d.y, d.radius, d.opacity, d.angle, d.stretch});
  return out;
}

Result<std::string> Studio::addBrushTip(const std::string& name, std::string png) {
  return done(editor_.addBrushTip(name, std::move(png)));
}

Result<> Studio::renameBrushTip(const std::string& tipId, const std::string& name) {
  return done(editor_.renameBrushTip(tipId, name));
}

Result<> Studio::removeBrushTip(const std::string& tipId) {
  return done(editor_.removeBrushTip(tipId));  // the editor puts the brush back on the round tip
}

std::vector<TipInfo> Studio::brushTips() const {
  std::vector<TipInfo> out;
  for (const BrushTip& t : document().tips) out.push_back({t.id, t.name, t.width, t.height});
  return out;
}

Result<std::span<const std::uint8_t>> Studio::brushTipPng(const std::string& tipId) const {
  for (const BrushTip& t : document().tips) {
    if (t.id == tipId)
      return std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(t.png.data()), t.png.size());
  }
  return refuse("no brush tip " + tipId);
}

Result<std::optional<PickedColour>> Studio::strokeColourAt(double cssX, double cssY) {
  if (!std::isfinite(cssX) || !std::isfinite(cssY)) return refuse("a point on the canvas needs finite numbers");
  // Through the pen's own mapping from the canvas to the scene, so a pick lands where a tap would.
  double record[pointer_record::kSize] = {};
  record[pointer_record::X] = cssX;
  record[pointer_record::Y] = cssY;
  const PointerEvent at = decodePointer(record, editor_.view());
  if (!at.positionOk) return refuse("that point is too far from the drawing");
  const DrawingView& drawing = drawingShown();
  // In the camera view the onion skins lie under the frame, tinted: only the frame's own colours are taken.
  const EvaluatedFrame* camera = paper_.cameraFrame();
  const std::size_t first = camera ? drawing.strokes.size() - std::min(drawing.strokes.size(), camera->drawing.size()) : 0;
  const double cssToScene = 1.0 / (editor_.view().zoom > 0 ? editor_.view().zoom : 1.0);
  return std::optional<PickedColour>(
      colourAt(drawing.strokes, first, at.scene, kTapSlackCss * cssToScene, 0.25 * cssToScene));
}

}  // namespace ink
