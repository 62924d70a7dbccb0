// Whole-stroke fit (recursive Schneider): the yardstick for the online fitter's economy. It sees
// the same prepared samples (sanitised, stabilised, without duplicates) and the same corners,
// fits each run between corners as one segment, and splits a run that is not within tolerance
// at its worst sample, with a central tangent there.
#include <vector>

#include "core/stroke/fit/corners.hpp"
#include "core/stroke/fit/fit_points.hpp"
#include "core/stroke/fit/scales.hpp"
#include "core/stroke/fit/segment_fit.hpp"
#include "core/stroke/fit/tangents.hpp"
#include "core/stroke/online_fitter.hpp"
#include "core/stroke/stabiliser.hpp"

namespace ink {

using namespace fit;

namespace {

struct BatchFitter {
  const FitPoints& pts;
  double tol, h;
  StrokePath out;
  SegmentFit fit;

  void append(const SegmentFit& f) {
    float widths[4], alphas[4];
    fitAttributes(pts, f, widths, alphas);
    Cubic c = f.curve;
    for (Vec2& q : c.p) q = pts.absolute(q);
    out.append(c, widths, alphas);
  }

  void fitRun(std::size_t first, std::size_t last, Vec2 t0, Vec2 t1) {
    fitSegment(pts, first, last, t0, t1, tol, fit);
    if (fit.within(tol) || last - first < 2) {
      append(fit);
      return;
    }
    std::size_t split = fit.error.worst;
    if (split <= first || split >= last) split = first + (last - first) / 2;
    Vec2 mid = centralTangent(pts, split, h);
    fitRun(first, split, t0, mid);
    fitRun(split, last, mid, t1);
  }
};

}  // namespace

StrokePath fitBatch(const std::vector<Sample>& samples, const FitSettings& settings,
                    const PressureCurve& pressure, Device device) {
  FitSettings s = usableSettings(settings);
  PressureCurve curve = effectivePressure(pressure, device);
  Stabiliser stabiliser(s.stabiliser);
  FitPoints pts;
  Vec2 lastRaw{0, 0};
  float lastPressure = kDefaultPressure;
  for (Sample sample : samples) {
    if (!sanitise(sample)) continue;
    lastRaw = Vec2{sample.x, sample.y};
    lastPressure = sample.pressure;
    pts.push(stabiliser.next(lastRaw), sample.pressure, curve);
  }
  StrokePath out;
  if (pts.empty()) return out;
  if (stabiliser.active()) pts.push(lastRaw, lastPressure, curve);
  if (pts.size() == 1) {
    out.points = {pts.origin};
    out.widths = {pts.width[0]};
    out.alphas = {pts.alpha[0]};
    return out;
  }
  CornerDetector corners(cornerScale(s.tolerance), s.cornerAngle);
  corners.update(pts, true);
  BatchFitter batch{pts, s.tolerance, tangentScale(s.tolerance), {}, {}};
  std::size_t first = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (i != pts.last() && !corners.isCorner(i)) continue;
    batch.fitRun(first, i, rightTangent(pts, first, batch.h), leftTangent(pts, i, batch.h));
    first = i;
  }
  return batch.out;
}

}  // namespace ink
