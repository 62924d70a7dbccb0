#include "core/stroke/fit/segment_fit.hpp"

#include "core/stroke/fit/least_squares.hpp"
#include "core/stroke/fit/scales.hpp"

namespace ink::fit {

void fitSegment(const FitPoints& pts, std::size_t first, std::size_t last, Vec2 t0, Vec2 t1,
                double tolerance, SegmentFit& out) {
  std::size_t n = last - first + 1;
  const Vec2* p = pts.p.data() + first;
  out.first = first;
  out.last = last;
  out.u.resize(n);
  double* u = out.u.data();
  chordLengthParameters(pts.arc.data() + first, n, u);
  out.curve = fitWithTangents(p, u, n, t0, t1);
  out.error = maxError(out.curve, p, u, n);
  // Reparameterising only pays when the fit is already close (Schneider's iteration error).
  for (int pass = 0; pass < kReparameterisations && out.error.distance > tolerance &&
                     out.error.distance < 4.0 * tolerance;
       ++pass) {
    if (!reparameterise(out.curve, p, n, u)) break;
    Cubic next = fitWithTangents(p, u, n, t0, t1);
    FitError e = maxError(next, p, u, n);
    // A pass that makes things worse ends the refinement; u then lags the curve by one Newton
    // step, which only the attribute fit sees.
    if (e.distance >= out.error.distance) break;
    out.curve = next;
    out.error = e;
  }
  out.error.worst += first;
}

void fitAttributes(const FitPoints& pts, const SegmentFit& fit, float widths[4], float alphas[4]) {
  std::size_t n = fit.last - fit.first + 1;
  const double* u = fit.u.data();
  widths[0] = pts.width[fit.first];
  widths[3] = pts.width[fit.last];
  fitInnerValues(pts.width.data() + fit.first, u, n, widths[0], widths[3], widths[1], widths[2]);
  alphas[0] = pts.alpha[fit.first];
  alphas[3] = pts.alpha[fit.last];
  fitInnerValues(pts.alpha.data() + fit.first, u, n, alphas[0], alphas[3], alphas[1], alphas[2]);
}

}  // namespace ink::fit
