// The App's brush calls: the pen's brush style and the render quality of brush strokes.
#include <cmath>
#include <optional>

#include "core/brush/dab.hpp"
#include "wasm/app.hpp"

namespace ink {

namespace {

bool within(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }
bool within(double v, BrushRange r) { return within(v, r.lo, r.hi); }

std::optional<BrushKind> kindFromName(const std::string& name) {
  if (name == "solid") return BrushKind::Solid;
  if (name == "paint") return BrushKind::Paint;
  if (name == "air") return BrushKind::Air;
  return std::nullopt;
}

}  // namespace

bool App::setBrushStyle(const std::string& kind, double softness, double spacing, double flowRate, double jitter,
                        const std::string& tipId) {
  std::optional<BrushKind> k = kindFromName(kind);
  if (!k) return refuse("the brush is 'solid', 'paint' or 'air', not '" + kind + "'");
  // The file's ranges (core/stroke/brush_style.hpp): a brush set here saves and loads as set.
  if (!within(softness, kSoftnessRange)) return refuse("softness is between 0 and 1");
  if (!within(spacing, kSpacingRange)) return refuse("spacing is between 0.01 and 10 of the diameter");
  if (!within(flowRate, kFlowRateRange)) return refuse("flow rate is between 0 and 1000 dabs per second");
  if (!within(jitter, kJitterRange)) return refuse("jitter is between 0 and 1 of the radius");
  if (!tipId.empty()) {
    bool known = false;
    for (const BrushTip& t : editor_.document().tips) known = known || t.id == tipId;
    if (!known) return refuse("there is no brush tip '" + tipId + "' in the project");
  }
  BrushStyle& b = brush().style.brush;
  b.kind = *k;
  b.softness = float(softness);
  b.spacing = float(spacing);
  b.flowRate = float(flowRate);
  b.jitter = float(jitter);
  b.tipId = tipId;
  lastError_.clear();
  return true;
}

bool App::setBrushOpacity(double opacity) {
  if (!within(opacity, 0, 1)) return refuse("opacity is between 0 and 1");
  brush().style.color.a = float(opacity);
  lastError_.clear();
  return true;
}

bool App::setRenderQuality(const std::string& level) {
  RenderQuality q;
  if (level == "balanced") {
    q.maskScale = 0.5f;
  } else if (level == "fast") {
    q.maskScale = 0.25f;
    q.smoothTips = false;
  } else if (level != "high") {
    return refuse("render quality is 'high', 'balanced' or 'fast', not '" + level + "'");
  }
  frames_.setQuality(q);
  quality_ = level;
  lastError_.clear();
  return true;
}

std::vector<float> App::shownDabs(int i) const {
  std::vector<float> out;
  const Stroke* s = shownStroke(i);
  if (!s || s->style.brush.kind == BrushKind::Solid) return out;
  std::vector<Dab> dabs;
  appendDabs(*s, dabs);
  out.reserve(dabs.size() * 5);
  for (const Dab& d : dabs) out.insert(out.end(), {d.x, d.y, d.radius, d.opacity, d.angle});
  return out;
}

}  // namespace ink
