#include "core/gas/gas_drawing.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/view_angles.hpp"

namespace ink {

namespace {

constexpr double kDegrees = 3.14159265358979323846 / 180;

bool finite(const GasPoint3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// How a stroke of a particle is written: as the animator drew it, or (common outlines) its
// outline alone, widened to twice its width because the interior drawn later covers the inner
// half, or its interior alone (the fill, the outline made transparent).
enum class Pass { AsDrawn, OutlineOnly, InteriorOnly };

// Only a solid closed stroke with a fill has an outline and an interior to draw apart.
bool splits(const Stroke& s) { return s.visible && s.closed && s.style.fill && s.style.brush.kind == BrushKind::Solid; }

// Copies only what differs from what the slot held (last frame's stroke there, usually of the
// same component): a frame of 10,000 particles writes tens of thousands of strokes.
template <class T>
void copyIfDifferent(const T& from, T& to) {
  if (!(to == from)) to = from;
}

// The style as `pass` writes it. Field by field, so that a slot holding last frame's outline or
// interior (its fill or colour changed by the pass) is not copied whole again every frame.
void styleInto(const StrokeStyle& from, Pass pass, StrokeStyle& to) {
  to.color = from.color;
  if (pass == Pass::InteriorOnly) to.color.a = 0;
  if (pass == Pass::OutlineOnly) to.fill.reset();
  else to.fill = from.fill;
  to.pressure = from.pressure;
  copyIfDifferent(from.brush, to.brush);  // holds the tip's id: a string
}

void placeInto(const Stroke& from, const DrawingTransform& place, Pass pass, Stroke& to) {
  copyIfDifferent(from.id, to.id);
  to.device = from.device;
  to.fit = from.fit;
  styleInto(from.style, pass, to.style);
  to.closed = from.closed;
  to.visible = from.visible;
  to.samples.clear();
  const std::size_t n = from.path.points.size();
  to.path.points.resize(n);
  const Vec2* q = from.path.points.data();
  Vec2* out = to.path.points.data();
  for (std::size_t k = 0; k < n; ++k) out[k] = place(q[k]);
  const float scale = place.widthScale * (pass == Pass::OutlineOnly ? 2.0f : 1.0f);
  const std::size_t w = from.path.widths.size();
  to.path.widths.resize(w);
  for (std::size_t k = 0; k < w; ++k) to.path.widths[k] = from.path.widths[k] * scale;
  copyIfDifferent(from.path.alphas, to.path.alphas);
  copyIfDifferent(from.flow, to.flow);
  copyIfDifferent(from.flowWeights, to.flowWeights);
  copyIfDifferent(from.flowRuns, to.flowRuns);
  copyIfDifferent(from.lean, to.lean);
}

Stroke& slot(std::vector<Stroke>& out, std::size_t i) {
  while (out.size() <= i) out.emplace_back();
  return out[i];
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
  if (c.yaw >= 0) qYaw = std::uint64_t(std::llround(wrapDegrees360(yaw) / kYawStep)) % std::uint64_t(360 / kYawStep);
  if (c.pitch >= 0) qPitch = std::uint64_t(std::llround(std::clamp(pitch, -90.0, 90.0) / kPitchStep) + 64);
  if (c.age >= 0) qAge = std::uint64_t(std::llround(std::clamp(age, 0.0, 1.0) * 100 / kAgeStep));
  const std::uint64_t key = std::uint64_t(component) << 24 | qYaw << 16 | qPitch << 8 | qAge;
  auto [it, fresh] = memo_.try_emplace(key, std::uint32_t(drawings_.size()));
  if (!fresh) return it->second;
  coords_.assign(c.rest.begin(), c.rest.end());
  if (c.yaw >= 0) coords_[std::size_t(c.yaw)] = double(qYaw) * kYawStep;
  if (c.pitch >= 0)
    coords_[std::size_t(c.pitch)] = std::clamp((double(qPitch) - 64) * kPitchStep, c.pitchMin, c.pitchMax);
  if (c.age >= 0) coords_[std::size_t(c.age)] = std::clamp(double(qAge) * kAgeStep, c.ageMin, c.ageMax);
  drawings_.emplace_back();
  c.cache->evaluate(coords_, drawings_.back());
  ++counts_.inbetweens;
  return it->second;
}

bool GasDrawing::prepare(const GasInstanceToDraw& instance, const DrawingTransform& whole, const GasParticle& p,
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
  std::size_t n = 0;
  for (std::size_t first = 0; first < order_.size();) {
    std::size_t last = first + 1;
    while (last < order_.size() && bucket[last] == bucket[first]) ++last;
    // Common outlines: the bucket's outlines first, then its interiors cover them where
    // particles overlap (9.3.3). Strokes that do not split are drawn as they are, in order.
    if (outlines) {
      for (std::size_t k = first; k < last; ++k) {
        const Placed& p = placed[order_[k]];
        if (!p.common) continue;
        for (const Stroke& s : drawings_[p.drawing])
          if (splits(s)) placeInto(s, p.place, Pass::OutlineOnly, slot(out, at + n++));
      }
    }
    for (std::size_t k = first; k < last; ++k) {
      const Placed& p = placed[order_[k]];
      for (const Stroke& s : drawings_[p.drawing]) {
        const Pass pass = outlines && p.common && splits(s) ? Pass::InteriorOnly : Pass::AsDrawn;
        placeInto(s, p.place, pass, slot(out, at + n++));
      }
    }
    first = last;
  }
  return n;
}

}  // namespace ink
