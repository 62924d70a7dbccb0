#pragma once
// The pen's settings for the next strokes, checked before they reach the editor: each value
// must be a number inside the range the project file holds (core/io/file_quantities.hpp), so a
// brush the animator can set always saves and loads as set, and each refusal names the range
// it checks (built from that range, so message and check never drift apart).
#include <string>
#include <string_view>

#include "core/base/fields.hpp"
#include "core/base/name_table.hpp"
#include "core/base/result.hpp"
#include "core/brush/brush_tip.hpp"
#include "core/editor/editor.hpp"
#include "core/render/render_data.hpp"

#include <span>

namespace ink {

inline constexpr NameTable<BrushKind, 3> kBrushKindNames{
    "the brush", {{{BrushKind::Solid, "solid"}, {BrushKind::Paint, "paint"}, {BrushKind::Air, "air"}}}};
inline constexpr NameTable<EraserMode, 2> kEraserModeNames{
    "the eraser", {{{EraserMode::WholeStroke, "whole"}, {EraserMode::Partial, "partial"}}}};

/// How paint and air brush strokes are painted: the brush kind and its tip (diameter and opacity
/// stay the pressure curve's widths and the colour's alpha).
struct BrushStyleSetting {
  std::string kind = "solid";
  double softness = 0, spacing = 0.25, flowRate = 20, jitter = 0;
  std::string tipId;
  bool tiltTurns = false;   // the tip turns with the pen's azimuth
  double tiltStretch = 0;   // 0..1: the tip stretches as the pen lies down
  static constexpr auto fields() {
    using B = BrushStyleSetting;
    return std::tuple{field("kind", &B::kind),           field("softness", &B::softness),
                      field("spacing", &B::spacing),     field("flowRate", &B::flowRate),
                      field("jitter", &B::jitter),       field("tipId", &B::tipId),
                      field("tiltTurns", &B::tiltTurns), field("tiltStretch", &B::tiltStretch)};
  }
};

/// Refused unless `v` is a number in lo..hi; the message reads "`what` is between lo and hi`unit`".
Result<> checkRange(double v, double lo, double hi, std::string_view what, std::string_view unit = "");
/// Refused unless every channel is a number in 0..1.
Result<> checkColour(Rgba c, std::string_view what);

Result<> setBrushColour(Brush& b, Rgba colour);
/// The pressure curve's widths (scene px, full width): 0 <= min <= max, max > 0.
Result<> setWidthRange(Brush& b, double minWidth, double maxWidth);
Result<> setPressure(Brush& b, bool enabled, double gamma);
Result<> setPressureOpacity(Brush& b, bool on, double minOpacity);
Result<> setStabiliser(Brush& b, double amount);
Result<> setTolerance(Brush& b, double scenePx);
Result<> setFill(Brush& b, bool fillClosed, Rgba colour);
/// The brush style; the tip must be "" (round) or one of `tips`.
Result<> setBrushStyle(Brush& b, const BrushStyleSetting& style, std::span<const BrushTip> tips);
Result<> setBrushOpacity(Brush& b, double opacity);
/// The brush as the page shows it.
BrushStyleSetting brushStyleOf(const Brush& b);

/// Brush masks' quality: "high", "balanced" (masks at half resolution) or "fast" (quarter
/// resolution, tips sampled nearest).
Result<RenderQuality> renderQualityNamed(std::string_view level);

}  // namespace ink
