#include "core/gas/gas_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/view_angles.hpp"
#include "core/gas/stroke_slot.hpp"

namespace ink {

namespace {

constexpr double kDegrees = 3.14159265358979323846 / 180;

bool finite(const GasPoint3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// std::llround without the library call (a frame rounds three times per particle): half away
// from zero, exactly, for |x| < 2^52; anything else (not a number, huge) goes to the library.
std::int64_t roundHalfAway(double x) {
  if (!(std::abs(x) < 0x1.0p52)) return std::llround(x);
  const std::int64_t whole = std::int64_t(x);  // toward zero
  const double rest = x - double(whole);       // exact
  return whole + (rest >= 0.5) - (rest <= -0.5);
}

// wrapDegrees360 without its call and fmod for the usual angles, within a turn of [0, 360)
// (fmod leaves those as they are, so this is its result exactly).
double wrapped360(double degrees) {
  if (degrees >= 0 && degrees < 360) return degrees;
  if (degrees < 0 && degrees > -360) {
    const double a = degrees + 360;
    return a >= 360 ? 0 : a;
  }
  return wrapDegrees360(degrees);
}

// Whether the model's level-1 extremes lie at more than one value of channel `i`: if not, the
// in-between is the same all along the channel, and it need not split the memo's key.
bool varies(const Model& model, std::size_t i) {
  const double* first = nullptr;
  for (const Extreme& x : model.extremes) {
    if (!x.partCoords.empty() || x.coords.size() <= i) continue;
    if (!first) first = &x.coords[i];
    else if (x.coords[i] != *first) return true;
  }
  return false;
}

}  // namespace

GasComponent gasComponent(const Model& model, const InbetweenCache& cache) {
  GasComponent c;
  c.cache = &cache;
  c.rest = model.defaultCoords();
  c.rest.resize(model.channels.size());
  for (std::size_t i = 0; i < model.channels.size(); ++i) {
    const Channel& ch = model.channels[i];
    if (!varies(model, i)) continue;  // left at its default: it changes nothing
    if (ch.kind == ChannelKind::Yaw && c.yaw < 0) c.yaw = int(i);
    if (ch.kind == ChannelKind::Pitch && c.pitch < 0) {
      c.pitch = int(i);
      c.pitchMin = std::min(ch.min, ch.max);
      c.pitchMax = std::max(ch.min, ch.max);
    }
    if (ch.kind == ChannelKind::Custom && ch.id == "age" && c.age < 0) {
      c.age = int(i);
      c.ageMin = std::min(ch.min, ch.max);
      c.ageMax = std::max(ch.min, ch.max);
    }
  }
  return c;
}

void GasDrawing::forgetInbetweens() {
  memo_.clear();
  drawings_.clear();
}

// The in-between of `component` at the quantised view and age; a channel the component lacks
// does not split the key, so a component without an age channel is in-betweened once per view.
std::uint32_t GasDrawing::inbetween(std::int32_t component, double yaw, double pitch, double age,
                                    const GasRepository& repository) {
  const GasComponent& c = repository[std::size_t(component)];
  std::uint64_t qYaw = 0, qPitch = 0, qAge = 0;
  if (c.yaw >= 0) qYaw = std::uint64_t(roundHalfAway(wrapped360(yaw) / kYawStep)) % std::uint64_t(360 / kYawStep);
  if (c.pitch >= 0) qPitch = std::uint64_t(roundHalfAway(std::clamp(pitch, -90.0, 90.0) / kPitchStep) + 64);
  if (c.age >= 0) qAge = std::uint64_t(roundHalfAway(std::clamp(age, 0.0, 1.0) * 100 / kAgeStep));
  const std::uint64_t key = std::uint64_t(component) << 24 | qYaw << 16 | qPitch << 8 | qAge;
  bool fresh = false;
  const std::uint32_t index = memo_.find(key, std::uint32_t(drawings_.size()), fresh);
  if (!fresh) return index;
  coords_.assign(c.rest.begin(), c.rest.end());
  if (c.yaw >= 0) coords_[std::size_t(c.yaw)] = double(qYaw) * kYawStep;
  if (c.pitch >= 0)
    coords_[std::size_t(c.pitch)] = std::clamp((double(qPitch) - 64) * kPitchStep, c.pitchMin, c.pitchMax);
  if (c.age >= 0) coords_[std::size_t(c.age)] = std::clamp(double(qAge) * kAgeStep, c.ageMin, c.ageMax);
  Memoised& m = drawings_.emplace_back();
  c.cache->evaluate(coords_, m.strokes);
  for (const Stroke& s : m.strokes) {
    m.looks.push_back(lookOf(s));
    m.splitting += m.looks.back().splits;
  }
  ++counts_.inbetweens;
  return index;
}

// Inlined into drawInto, its one caller: a call per particle otherwise (the compiler finds it too big).
[[gnu::always_inline]] inline bool GasDrawing::prepare(const GasInstanceToDraw& instance, const DrawingTransform& whole, const GasParticle& p,
                         const GasRepository& repository, Placed& out, double& depth) {
  const GasSpec& spec = *instance.spec;
  // Physics took the particle over with an after-physics component (when there are any).
  const std::span<const std::int32_t> list =
      p.afterPhysics ? instance.afterPhysics : p.speedline ? instance.speedlines : instance.components;
  if (p.component >= list.size() || list[p.component] < 0) return false;
  const std::int32_t component = list[p.component];
  if (std::size_t(component) >= repository.size() || !repository[std::size_t(component)].cache) return false;
  if (!finite(p.position) || !std::isfinite(p.age) || !std::isfinite(p.roll) || !std::isfinite(p.yaw) ||
      !std::isfinite(p.pitch))
    return false;

  const Placement& at = instance.placement;
  double roll = at.roll + p.roll;
  // A component is drawn pointing up (the drawing's -y): turned so that up is where it travels.
  if (spec.alignToFlow && (p.direction.x != 0 || p.direction.y != 0))
    roll += std::atan2(p.direction.x, -p.direction.y) / kDegrees;
  const double scale = spec.size * at.scale;
  out.place.origin = whole(Vec2{p.position.x, p.position.y});
  out.place.c = std::cos(roll * kDegrees) * scale;
  out.place.s = std::sin(roll * kDegrees) * scale;
  out.place.widthScale = float(scale);
  out.place.identity = false;
  if (!std::isfinite(out.place.origin.x) || !std::isfinite(out.place.origin.y) || !std::isfinite(out.place.c) ||
      !std::isfinite(out.place.s))
    return false;
  out.common = spec.outlines == GasOutlines::Common;
  out.drawing = inbetween(component, instance.yaw + p.yaw, instance.pitch + p.pitch, p.age, repository);
  depth = at.depth - p.position.z * at.scale;
  return std::isfinite(depth);
}

std::size_t GasDrawing::drawInto(std::span<const GasInstanceToDraw> block, const GasRepository& repository,
                                 std::vector<Stroke>& out, std::size_t at) {
  counts_ = {};
  if (drawings_.size() > kMemoLimit) forgetInbetweens();
  regular_.clear();
  speedline_.clear();
  regularDepth_.clear();
  speedlineDepth_.clear();
  double range = 0;
  for (const GasInstanceToDraw& instance : block) {
    if (!instance.spec) continue;
    if (range == 0) range = instance.spec->bucketDepth;  // the first phenomenon's range
    const DrawingTransform whole = drawingTransform(instance.placement);
    for (const GasParticle& p : instance.particles) {
      Placed placed;
      double depth = 0;
      if (!prepare(instance, whole, p, repository, placed, depth)) {
        ++counts_.skipped;
        continue;
      }
      (p.speedline ? speedline_ : regular_).push_back(placed);
      (p.speedline ? speedlineDepth_ : regularDepth_).push_back(depth);
    }
  }
  counts_.regular = regular_.size();
  counts_.speedlines = speedline_.size();
  std::size_t n = emitSorted(regular_, regularDepth_, range, true, out, at);
  n += emitSorted(speedline_, speedlineDepth_, range, false, out, at + n);  // always on top (9.4)
  return n;
}

std::size_t GasDrawing::emitSorted(const std::vector<Placed>& placed, const std::vector<double>& depth, double range,
                                   bool outlines, std::vector<Stroke>& out, std::size_t at) {
  buckets_.sort(depth, range, order_);
  const std::vector<std::uint32_t>& bucket = buckets_.bucketOf();
  // Every slot this pass writes, made at once (grown, never shrunk).
  std::size_t total = 0;
  for (const Placed& p : placed) {
    const Memoised& m = drawings_[p.drawing];
    total += m.strokes.size() + (outlines && p.common ? m.splitting : 0);
  }
  if (out.size() < at + total) out.resize(at + total);
  Stroke* slot = out.data() + at;
  for (std::size_t first = 0; first < order_.size();) {
    std::size_t last = first + 1;
    while (last < order_.size() && bucket[last] == bucket[first]) ++last;
    // Common outlines: the bucket's outlines first, then its interiors cover them where
    // particles overlap (9.3.3). Strokes that do not split are drawn as they are, in order.
    // An interior's points are its outline's, placed the same: copied from the outline's slot.
    const Stroke* outline = slot;
    if (outlines) {
      for (std::size_t k = first; k < last; ++k) {
        const Placed& p = placed[order_[k]];
        if (!p.common) continue;
        const Memoised& m = drawings_[p.drawing];
        for (std::size_t i = 0; i < m.strokes.size(); ++i)
          if (m.looks[i].splits) placeStrokeInto(m.strokes[i], m.looks[i], p.place, StrokePass::OutlineOnly, *slot++);
      }
    }
    for (std::size_t k = first; k < last; ++k) {
      const Placed& p = placed[order_[k]];
      const Memoised& m = drawings_[p.drawing];
      const bool split = outlines && p.common;
      for (std::size_t i = 0; i < m.strokes.size(); ++i) {
        if (split && m.looks[i].splits)
          placeStrokeInto(m.strokes[i], m.looks[i], p.place, StrokePass::InteriorOnly, *slot++,
                          (outline++)->path.points.data());
        else
          placeStrokeInto(m.strokes[i], m.looks[i], p.place, StrokePass::AsDrawn, *slot++);
      }
    }
    first = last;
  }
  return total;
}

}  // namespace ink
