#include "core/studio/brush_settings.hpp"

#include <cmath>

#include "core/base/number_text.hpp"
#include "core/io/file_quantities.hpp"

namespace ink {
namespace {

/// A range's end as the animator reads it: "0.005", "10", "1000".
std::string number(double v) { return numberText(v, 6); }

Result<> checkQuantity(double v, io::Quantity q, std::string_view what, std::string_view unit = "") {
  return checkRange(v, q.lo, q.hi, what, unit);
}

}  // namespace

Result<> checkColour(Rgba c, std::string_view what) {
  for (float v : {c.r, c.g, c.b, c.a}) {
    if (!(std::isfinite(v) && v >= 0 && v <= 1)) return refuse(std::string(what) + "'s channels are between 0 and 1");
  }
  return {};
}

Result<> checkRange(double v, double lo, double hi, std::string_view what, std::string_view unit) {
  if (std::isfinite(v) && v >= lo && v <= hi) return {};
  return refuse(std::string(what) + " is between " + number(lo) + " and " + number(hi) + std::string(unit));
}

Result<> setBrushColour(Brush& b, Rgba colour) {
  if (auto r = checkColour(colour, "the colour"); !r) return r;
  b.style.color = colour;
  return {};
}

Result<> setWidthRange(Brush& b, double minWidth, double maxWidth) {
  if (auto r = checkQuantity(minWidth, io::kWidth, "the smallest width", " px"); !r) return r;
  if (auto r = checkQuantity(maxWidth, io::kWidth, "the largest width", " px"); !r) return r;
  if (!(maxWidth > 0)) return refuse("the largest width must be more than 0 px");
  if (minWidth > maxWidth) return refuse("the smallest width is at most the largest");
  b.style.pressure.minWidth = float(minWidth);
  b.style.pressure.maxWidth = float(maxWidth);
  return {};
}

Result<> setPressure(Brush& b, bool enabled, double gamma) {
  if (auto r = checkQuantity(gamma, io::kGamma, "the pressure curve's gamma"); !r) return r;
  b.style.pressure.enabled = enabled;
  b.style.pressure.gamma = float(gamma);
  return {};
}

Result<> setPressureOpacity(Brush& b, bool on, double minOpacity) {
  if (auto r = checkQuantity(minOpacity, io::kFraction, "the opacity at no pressure"); !r) return r;
  b.style.pressure.drivesOpacity = on;
  b.style.pressure.minOpacity = float(minOpacity);
  return {};
}

Result<> setStabiliser(Brush& b, double amount) {
  if (auto r = checkQuantity(amount, io::kFraction, "the stabiliser"); !r) return r;
  b.fit.stabiliser = amount;
  return {};
}

Result<> setTolerance(Brush& b, double scenePx) {
  if (auto r = checkQuantity(scenePx, io::kTolerance, "the fitting tolerance", " px"); !r) return r;
  b.fit.tolerance = scenePx;
  return {};
}

Result<> setFill(Brush& b, bool fillClosed, Rgba colour) {
  if (auto r = checkColour(colour, "the fill colour"); !r) return r;
  b.fillClosed = fillClosed;
  b.style.fill = colour;
  return {};
}

Result<> setBrushStyle(Brush& b, const BrushStyleSetting& s, std::span<const BrushTip> tips) {
  Result<BrushKind> kind = kBrushKindNames.parse(s.kind);
  if (!kind) return kind.refusal();
  if (auto r = checkRange(s.softness, kSoftnessRange.lo, kSoftnessRange.hi, "softness"); !r) return r;
  if (auto r = checkRange(s.spacing, kSpacingRange.lo, kSpacingRange.hi, "spacing", " of the diameter"); !r) return r;
  if (auto r = checkRange(s.flowRate, kFlowRateRange.lo, kFlowRateRange.hi, "flow rate", " dabs per second"); !r)
    return r;
  if (auto r = checkRange(s.jitter, kJitterRange.lo, kJitterRange.hi, "jitter", " of the radius"); !r) return r;
  if (auto r = checkRange(s.tiltStretch, kTiltStretchRange.lo, kTiltStretchRange.hi, "tilt stretch"); !r) return r;
  if (!s.tipId.empty()) {
    bool known = false;
    for (const BrushTip& t : tips) known = known || t.id == s.tipId;
    if (!known) return refuse("there is no brush tip '" + s.tipId + "' in the project");
  }
  BrushStyle& style = b.style.brush;
  style.kind = kind.value();
  style.softness = float(s.softness);
  style.spacing = float(s.spacing);
  style.flowRate = float(s.flowRate);
  style.jitter = float(s.jitter);
  style.tipId = s.tipId;
  style.tiltTurns = s.tiltTurns;
  style.tiltStretch = float(s.tiltStretch);
  return {};
}

Result<> setBrushOpacity(Brush& b, double opacity) {
  if (auto r = checkRange(opacity, 0, 1, "opacity"); !r) return r;
  b.style.color.a = float(opacity);
  return {};
}

BrushStyleSetting brushStyleOf(const Brush& b) {
  const BrushStyle& s = b.style.brush;
  return {std::string(kBrushKindNames.name(s.kind)), s.softness, s.spacing, s.flowRate, s.jitter, s.tipId,
          s.tiltTurns, s.tiltStretch};
}

Result<RenderQuality> renderQualityNamed(std::string_view level) {
  RenderQuality q;
  if (level == "high") return q;
  if (level == "balanced") {
    q.maskScale = 0.5f;
    return q;
  }
  if (level == "fast") {
    q.maskScale = 0.25f;
    q.smoothTips = false;
    return q;
  }
  return refuse("render quality is 'high', 'balanced' or 'fast', not '" + std::string(level) + "'");
}

}  // namespace ink
