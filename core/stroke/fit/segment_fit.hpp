#pragma once
// One segment fitted to a run of samples: least squares with given end tangents, refined by
// Newton reparameterisation until it is within tolerance (or stops improving).
#include <cstddef>
#include <vector>

#include "core/geom/cubic.hpp"
#include "core/stroke/fit/fit_points.hpp"
#include "core/stroke/fit/reparameterise.hpp"

namespace ink::fit {

struct SegmentFit {
  std::size_t first = 0, last = 0;  // sample range [first, last] of pts
  Cubic curve;                      // relative to pts.origin
  FitError error;                   // worst is an index into pts
  std::vector<double> u;            // parameter of each sample of the range
  bool within(double tolerance) const { return error.distance <= tolerance; }
};

/// Fits samples [first, last] (last > first) with unit tangents t0 (leaving first) and t1
/// (arriving at last). `out.u` is reused as scratch, so a SegmentFit kept across calls saves
/// allocations.
void fitSegment(const FitPoints& pts, std::size_t first, std::size_t last, Vec2 t0, Vec2 t1,
                double tolerance, SegmentFit& out);

/// Widths and opacities of a fitted segment at its four control points (ends from the samples,
/// inner values by least squares over the same parameters).
void fitAttributes(const FitPoints& pts, const SegmentFit& fit, float widths[4], float alphas[4]);

}  // namespace ink::fit
