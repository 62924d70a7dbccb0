#include "core/brush/dab.hpp"

#include <algorithm>
#include <cmath>

#include "core/brush/dab_hash.hpp"
#include "core/brush/dab_limits.hpp"
#include "core/brush/path_measure.hpp"
#include "core/stroke/pen_lean.hpp"

namespace ink {

namespace {

constexpr double kTwoPi = 6.283185307179586;

bool finite(const std::vector<float>& v) {
  return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

// A path appendDabs can trust: consistent sizes, finite values.
bool wellFormed(const Stroke& stroke) {
  const StrokePath& p = stroke.path;
  if (p.points.empty() || (p.points.size() - 1) % 3 != 0) return false;
  if (p.widths.size() != p.points.size() || p.alphas.size() != p.points.size()) return false;
  if (!finite(p.widths) || !finite(p.alphas) || !finite(stroke.lean)) return false;
  if (!std::all_of(p.points.begin(), p.points.end(),
                   [](Vec2 q) { return std::isfinite(q.x) && std::isfinite(q.y); }))
    return false;
  const BrushStyle& b = stroke.style.brush;
  return std::isfinite(stroke.style.color.a) && std::isfinite(b.spacing) && b.spacing > 0 &&
         std::isfinite(b.jitter) && std::isfinite(b.tiltStretch);
}

// Builds one dab at a place of the path; `index` keys its jitter and angle.
struct DabMaker {
  const Stroke& stroke;
  float alpha;          // colour alpha
  float jitter;         // fraction of the radius
  std::uint32_t seed;

  // A point of the disc of jitter x radius, in scene axes (a frame along the curve would turn
  // abruptly at a corner and make the dabs there jump): the square of two hashes mapped onto
  // the disc (elliptical grid mapping, no trigonometry per dab). Single precision is ample for
  // an offset of a few pixels and halves the square roots' cost.
  Vec2 offset(float radius, std::uint32_t index) const {
    float u = 2.0f * dab::unit(seed, index, 0) - 1, v = 2.0f * dab::unit(seed, index, 1) - 1;
    float reach = jitter * radius;
    return Vec2{reach * u * std::sqrt(1 - 0.5f * v * v), reach * v * std::sqrt(1 - 0.5f * u * u)};
  }

  // `fromPrevious` > 0: the jitter offset is mixed from the previous dab's by that much (a swept
  // stroke's riding dab, which must start where the previous dab is).
  Dab at(Vec2 centre, float width, float pathAlpha, float fade, std::uint32_t index, float fromPrevious = 0) const {
    Dab d;
    d.radius = std::max(width, 0.0f) * 0.5f;
    d.opacity = std::clamp(alpha * pathAlpha * fade, 0.0f, 1.0f);
    d.angle = float(kTwoPi * dab::unit(seed, index, 2));
    if (jitter > 0) {
      Vec2 own = offset(d.radius, index);
      centre += fromPrevious > 0 && index > 0 ? glm::mix(own, offset(d.radius, index - 1), double(fromPrevious)) : own;
    }
    d.x = float(centre.x), d.y = float(centre.y);
    return d;
  }

  // One set of Bernstein weights at the place serves position, width and opacity.
  Dab onPath(dab::Place p, float fade, std::uint32_t index, float fromPrevious = 0) const {
    const std::size_t i = 3 * std::size_t(p.segment);
    const Vec2* q = &stroke.path.points[i];
    const float* w = &stroke.path.widths[i];
    const float* a = &stroke.path.alphas[i];
    const double t = p.t, r = 1 - t;
    const double b0 = r * r * r, b1 = 3 * r * r * t, b2 = 3 * r * t * t, b3 = t * t * t;
    return at(b0 * q[0] + b1 * q[1] + b2 * q[2] + b3 * q[3], float(b0 * w[0] + b1 * w[1] + b2 * w[2] + b3 * w[3]),
              float(b0 * a[0] + b1 * a[1] + b2 * a[2] + b3 * a[3]), fade, index, fromPrevious);
  }
};

// The pen's lean at a fraction of the arc turns and stretches the dab's tip.
void leanTip(Dab& d, const Stroke& stroke, double fraction) {
  const TipPose pose = tipPose(leanAt(stroke.lean, fraction), stroke.style.brush);
  d.angle = pose.angle;
  d.stretch = pose.stretch;
}

// Integral of the hat function max(0, 1 - |x|) from -infinity to x.
double hatBelow(double x) {
  if (x <= -1) return 0;
  if (x <= 0) return 0.5 * (x + 1) * (x + 1);
  if (x < 1) return 1 - 0.5 * (1 - x) * (1 - x);
  return 1;
}

// The airbrush's flow, as extra dabs' worth of paint on each dab of the lattice 0..extra.size()-1
// (lattice positions x = u / stretch, the last slot possibly the riding tip). Each interval
// between consecutive ticks of a run spreads `weight` dabs evenly over [xa, xb], shared
// between lattice dabs by hat weights, so the paint moves continuously with the ticks and the
// lattice and sums to the number of intervals.
class FlowLattice {
 public:
  FlowLattice(std::vector<float>& extra, double end) : extra_(extra), end_(end) {}
  void spread(double xa, double xb, double weight) {
    xa = std::clamp(xa, 0.0, end_), xb = std::clamp(xb, 0.0, end_);
    if (xb < xa) std::swap(xa, xb);
    const double span = xb - xa;
    const long last = long(extra_.size()) - 1;
    if (span < 1e-6) {
      const double mid = 0.5 * (xa + xb);
      const long k = std::min(long(mid), last);
      const double f = mid - double(k);
      extra_[std::size_t(k)] += float(weight * (1 - f));
      if (f > 0 && k < last) extra_[std::size_t(k + 1)] += float(weight * f);
      return;
    }
    for (long k = long(xa); k <= std::min(long(xb) + 1, last); ++k)
      extra_[std::size_t(k)] += float(weight * (hatBelow(xb - double(k)) - hatBelow(xa - double(k))) / span);
  }

 private:
  std::vector<float>& extra_;
  double end_;
};

// Calls f(a, b, weight) for each interval of flow paint: consecutive ticks of one run.
template <class F>
void forEachFlowInterval(const Stroke& stroke, F f) {
  const auto& flow = stroke.flow;
  const std::size_t n = std::min(flow.size(), dab::kMaxFlowDabs + 1);
  const bool weighted = stroke.flowWeights.size() == flow.size();
  std::size_t run = 0;  // index into flowRuns of the next run start
  for (std::size_t i = 0; i + 1 < n; ++i) {
    while (run < stroke.flowRuns.size() && stroke.flowRuns[run] <= i) ++run;
    if (run < stroke.flowRuns.size() && stroke.flowRuns[run] == i + 1) continue;  // i ends its run
    const float weight = weighted ? stroke.flowWeights[i] : 1.0f;
    if (!std::isfinite(flow[i]) || !std::isfinite(flow[i + 1]) || !(weight > 0)) continue;
    f(std::clamp(double(flow[i]), 0.0, 1.0), std::clamp(double(flow[i + 1]), 0.0, 1.0), std::min(weight, 1.0f));
  }
}

// Lays `extra` dabs' worth of paint onto dabs whose own paint is `base` (unfaded opacity): n
// dabs of opacity a over one another cover 1 - (1 - a)^n.
void layFlow(Dab& d, float base, float extra) {
  if (!(extra > 0)) return;
  const float rest = std::pow(1.0f - std::clamp(base, 0.0f, 1.0f), extra);
  d.opacity = std::clamp(1.0f - (1.0f - d.opacity) * rest, 0.0f, 1.0f);
}

void appendDot(const Stroke& stroke, const DabMaker& make, std::vector<Dab>& out) {
  const StrokePath& p = stroke.path;
  Dab d = make.at(p.points[0], p.widths[0], p.alphas[0], 1.0f, 0);
  if (usesTilt(stroke.style.brush) && !stroke.lean.empty()) leanTip(d, stroke, 0);
  if (stroke.style.brush.kind == BrushKind::Air) {
    double extra = 0;
    forEachFlowInterval(stroke, [&](double, double, float weight) { extra += weight; });
    layFlow(d, d.opacity, float(extra));
  }
  out.push_back(d);
}

// Paint that lives on an approximate 3D object (core/approx): the frame placed every dab
// already, its opacity holding the colour's alpha, the pressure and the particle's visibility,
// so each is painted as it is, upright (stretch 1), with no spacing, jitter or flow of its own.
// A swept stroke keeps its dabs of no opacity: the sweep fades to them (core/approx/paint_views).
void appendPlacedDabs(const std::vector<PaintDab>& placed, bool swept, std::vector<Dab>& out) {
  for (const PaintDab& p : placed) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.radius) || !std::isfinite(p.opacity) ||
        !std::isfinite(p.angle) || !(p.radius > 0) || !(swept ? p.opacity >= 0 : p.opacity > 0))
      continue;
    Dab d;
    d.x = p.x, d.y = p.y;
    d.radius = p.radius;
    d.opacity = std::min(p.opacity, 1.0f);
    d.angle = p.angle;
    out.push_back(d);
  }
}

}  // namespace

void appendDabs(const Stroke& stroke, std::vector<Dab>& out) {
  const BrushKind kind = stroke.style.brush.kind;
  if (kind != BrushKind::Paint && kind != BrushKind::Air) return;
  if (!stroke.paintDabs.empty()) return appendPlacedDabs(stroke.paintDabs, sweptDabs(stroke.style.brush), out);
  if (!wellFormed(stroke)) return;
  const BrushStyle& brush = stroke.style.brush;
  DabMaker make{stroke, stroke.style.color.a, std::max(brush.jitter, 0.0f), brush.seed};
  if (stroke.path.segmentCount() == 0) return appendDot(stroke, make, out);

  static thread_local dab::PathMeasure measure;
  if (!measure.build(stroke.path, brush.spacing)) return;
  // Past the cap the spacing stretches (continuously) so the stroke keeps kMaxDabsAlong dabs.
  const double total = measure.totalU();
  const double stretch = std::max(1.0, total / double(dab::kMaxDabsAlong));
  const double last = total / stretch;
  const auto whole = std::uint32_t(std::floor(last));
  const std::size_t first = out.size();
  for (std::uint32_t k = 0; k <= whole; ++k) out.push_back(make.onPath(measure.atU(k * stretch), 1.0f, k));
  // The next dab rides the tip while the stroke grows towards it, fading in: no popping. A
  // swept stroke already reaches the tip, so its riding dab is whole; its jitter grows from
  // the previous dab's to its own, so it starts exactly on the previous dab.
  const float fade = float(last - whole);
  const bool swept = sweptDabs(brush);
  float tipBase = 0;
  if (fade > 0) {
    out.push_back(make.onPath(measure.atU(total), 1.0f, whole + 1, swept ? 1.0f - fade : 0.0f));
    tipBase = out.back().opacity;
    if (!swept) out.back().opacity *= fade;
  }
  const std::size_t count = out.size() - first;

  if (usesTilt(brush) && !stroke.lean.empty() && measure.totalS() > 0) {
    const double length = measure.totalS();
    for (std::size_t k = 0; k < count; ++k) {
      const double u = k <= whole ? double(k) * stretch : total;
      leanTip(out[first + k], stroke, measure.sAtU(u) / length);
    }
  }

  if (kind != BrushKind::Air || stroke.flow.size() < 2) return;
  static thread_local std::vector<float> extra;
  extra.assign(count, 0.0f);
  FlowLattice lattice(extra, last);
  const double length = measure.totalS();
  forEachFlowInterval(stroke, [&](double a, double b, float weight) {
    lattice.spread(measure.uAtS(a * length) / stretch, measure.uAtS(b * length) / stretch, weight);
  });
  for (std::size_t k = 0; k <= whole; ++k) layFlow(out[first + k], out[first + k].opacity, extra[k]);
  // The riding dab is a fraction `fade` of a dab, its flow too: with an opaque brush any flow
  // at all would make it whole at once.
  if (count > whole + 1) {
    Dab& d = out[first + whole + 1];
    d.opacity = tipBase;
    layFlow(d, tipBase, extra[whole + 1]);
    d.opacity *= fade;
  }
}

}  // namespace ink
