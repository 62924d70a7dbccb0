// Paint per extreme and per frame (Listing 5.1): "for all extreme frames, calculate 3D position
// of particle, transform 3D position to screen space, store position" once per change of the
// model; then each frame only blends the stored places as control points are blended.
#include "core/approx/paint_views.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/approx/object_pose.hpp"
#include "core/approx/paint_particles.hpp"

namespace ink {

namespace {

constexpr double kPi = 3.14159265358979323846;

// How much of a particle shows for its view normal `n` (unit): all of it facing the viewer by
// kFadeBand or more, none edge-on or turned away, linear between.
float visibilityOf(const glm::dvec3& n) { return float(std::clamp(-n.z / kFadeBand, 0.0, 1.0)); }

// A paint brush with the round tip is drawn swept, each dab joined to the next (core/brush
// sweptDabs): there a dab faded out next to a shown one is kept, so the sweep fades into the
// hidden run instead of jumping across it.
bool sweptBrush(const BrushStyle& b) { return b.kind == BrushKind::Paint && b.tipId.empty(); }

}  // namespace

std::size_t PaintViews::particleCount() const {
  std::size_t n = 0;
  for (const StrokeViews& s : strokes_) n += s.count;
  return n;
}

void PaintViews::build(const Model& model, const ApproxSpec& spec, const std::vector<ApproxMesh>& meshes) {
  extremes_ = model.extremes.size();
  const std::size_t objects = spec.objects.size();
  // Each object's map and what follows from it, per extreme: an extreme without a pose shows
  // the objects at rest.
  std::vector<ObjectToView> maps(extremes_ * objects);
  std::vector<double> scales(maps.size()), turns(maps.size());
  std::vector<char> built(objects);
  for (std::size_t o = 0; o < objects; ++o) built[o] = o < meshes.size() && !meshes[o].triangles.empty();
  for (std::size_t e = 0; e < extremes_; ++e) {
    const ApproxPose* pose = spec.poseOf(model.extremes[e].id);
    ApproxPose padded;
    if (pose) {
      padded = *pose;
      padded.objects.resize(objects);  // the checks make them equal; a short list poses the rest at rest
    }
    for (std::size_t o = 0; o < objects; ++o) {
      const glm::dvec3 centre = built[o] ? glm::dvec3(meshes[o].centre) : glm::dvec3(0);
      ObjectToView& m = maps[e * objects + o];
      m = pose ? objectToView(padded, o, centre, spec.pivot) : restToView();
      scales[e * objects + o] = meanScale(m);
      turns[e * objects + o] = angleOfTurn(m);
    }
  }

  strokes_.resize(spec.paint.size());
  for (std::size_t i = 0; i < spec.paint.size(); ++i) {
    const PaintStroke& paint = spec.paint[i];
    StrokeViews& s = strokes_[i];
    s.id = paint.id;
    s.primitive = paint.primitive;
    s.style = paint.style;
    if (s.style.brush.kind == BrushKind::Solid) s.style.brush.kind = BrushKind::Paint;
    s.count = paint.particles.size();
    const std::size_t n = extremes_ * s.count;
    s.x.assign(n, 0);
    s.y.assign(n, 0);
    s.radius.assign(n, 0);
    s.alpha.assign(n, 0);
    s.angle.assign(n, 0);
    for (std::size_t e = 0; e < extremes_; ++e) {
      for (std::size_t p = 0; p < s.count; ++p) {
        const SurfaceParticle& q = paint.particles[p];
        const std::size_t at = e * s.count + p;
        if (q.object >= objects || !built[q.object]) continue;  // nowhere to be: invisible
        const std::size_t k = e * objects + q.object;
        const ObjectToView& m = maps[k];
        const glm::dvec3 v = m.point(glm::dvec3(q.position));
        glm::dvec3 n = m.normals * glm::dvec3(q.normal);
        const double length = glm::length(n);
        const double radius = double(q.radius) * scales[k];
        double angle = double(q.angle) + turns[k];
        // Angles are blended linearly: each extreme's is taken the short way round from the first's.
        if (e > 0) angle = double(s.angle[p]) + std::remainder(angle - double(s.angle[p]), 2 * kPi);
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(radius) || !std::isfinite(angle) ||
            !(length > 1e-12) || !std::isfinite(length))
          continue;
        s.x[at] = float(v.x);
        s.y[at] = float(v.y);
        s.radius[at] = float(radius);
        s.angle[at] = float(angle);
        s.alpha[at] = visibilityOf(n / length) * std::clamp(q.opacity, 0.0f, 1.0f);
      }
    }
  }
}

void PaintViews::evaluate(std::size_t i, const Blend& blend, const DrawingTransform& place, Stroke& out) const {
  const StrokeViews& s = strokes_[i];
  if (out.id != s.id) out.id = s.id;
  out.device = Device::Pen;
  out.fit = FitSettings{};
  out.samples.clear();
  out.path.points.clear();
  out.path.widths.clear();
  out.path.alphas.clear();
  out.style = s.style;
  out.closed = false;
  out.visible = true;
  out.flow.clear();
  out.flowWeights.clear();
  out.flowRuns.clear();
  out.lean.clear();

  // Sum of weight x extreme, field by field (a few multiply-adds per particle).
  std::vector<PaintDab>& dabs = out.paintDabs;
  const std::size_t count = s.count;
  dabs.assign(count, PaintDab{});
  for (const ExtremeWeight& w : blend.weights) {
    if (w.extreme >= extremes_ || w.weight == 0) continue;
    const float k = float(w.weight);
    const std::size_t base = w.extreme * count;
    const float *x = s.x.data() + base, *y = s.y.data() + base, *r = s.radius.data() + base;
    const float *a = s.alpha.data() + base, *t = s.angle.data() + base;
    for (std::size_t p = 0; p < count; ++p) {
      PaintDab& d = dabs[p];
      d.x += k * x[p];
      d.y += k * y[p];
      d.radius += k * r[p];
      d.opacity += k * a[p];
      d.angle += k * t[p];
    }
  }
  // Placed on the screen as the instance's curves are.
  const float turn = place.identity ? 0.0f : float(std::atan2(place.s, place.c));
  const std::size_t last = count;
  std::size_t kept = 0;
  const bool edges = sweptBrush(s.style.brush);
  bool shownBefore = false;
  for (std::size_t p = 0; p < last; ++p) {
    PaintDab d = dabs[p];
    d.opacity = std::clamp(d.opacity, 0.0f, 1.0f);
    d.radius = std::max(d.radius, 0.0f);
    const bool shown = d.opacity > 0;
    const bool nextShown = p + 1 < last && dabs[p + 1].opacity > 0;
    const bool keep = shown || (edges && (shownBefore || nextShown));
    shownBefore = shown;
    if (!keep) continue;
    if (!place.identity) {
      const Vec2 q = place(Vec2{d.x, d.y});
      d.x = float(q.x), d.y = float(q.y);
      d.radius *= place.widthScale;
      d.angle += turn;
    }
    dabs[kept++] = d;
  }
  dabs.resize(kept);
}

}  // namespace ink
