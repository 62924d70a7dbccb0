#pragma once
// Fits cubic Bézier segments to pen samples while the stroke is being drawn.
//
// Greedy and incremental, in the manner of Schneider's least-squares fit with Newton
// reparameterisation: the open tail segment is refitted as samples arrive and grows as long as
// every sample of it stays within tolerance; when it cannot, the last good fit is committed and a
// new tail starts at its end with the same tangent (G1). Corners (sharp turns) end a segment with
// free tangents on both sides. Committed segments never change.
#include <cstddef>
#include <vector>

#include "core/stroke/fit_settings.hpp"
#include "core/stroke/sample.hpp"
#include "core/stroke/stroke_path.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

class OnlineFitter {
 public:
  OnlineFitter(FitSettings settings, PressureCurve pressure, Device device);

  /// Adds one sample (scene px). Non-finite positions are dropped, non-finite or out-of-range
  /// pressure is clamped; returns false if the sample was dropped.
  bool add(const Sample& s);
  /// Ends the stroke: every remaining sample is committed.
  void finish();

  /// Committed segments only (stable while drawing).
  const StrokePath& committed() const { return committed_; }
  /// Number of committed segments.
  std::size_t committedSegments() const { return committed_.segmentCount(); }
  /// Committed segments followed by the current fit of the open tail (what to draw now).
  StrokePath current() const;
  /// Samples accepted so far (after dropping bad ones), in order.
  const std::vector<Sample>& samples() const { return samples_; }

 private:
  struct Impl;
  FitSettings settings_;
  PressureCurve pressure_;
  Device device_;
  std::vector<Sample> samples_;
  StrokePath committed_;
  // Private state of the algorithm lives in online_fitter.cpp.
  std::size_t tailStart_ = 0;
};

/// Whole-stroke (batch) fit of the same samples with the same tolerance: recursive Schneider.
/// The reference the online fitter's segment count is measured against.
StrokePath fitBatch(const std::vector<Sample>& samples, const FitSettings& settings,
                    const PressureCurve& pressure, Device device);

}  // namespace ink
