#pragma once
// Fits cubic Bézier segments to pen samples while the stroke is being drawn (fitter version
// kFitterVersion; docs/fitting.md has the full story).
//
// Greedy and incremental, in the manner of Schneider's least-squares fit with Newton
// reparameterisation. The open tail segment runs from the end of the committed curve to the
// newest sample. Each sample whose corner status is settled (the line has gone a few px past
// it, see fit/corners.hpp) may extend the tail: the tail is refitted with its start tangent
// fixed and its end tangent estimated at that sample (central; one-sided where the central one
// fails, as it does just before a corner, and at a corner), and it keeps growing as long as
// every sample of it stays within tolerance. A long tail is tried only every 1/16 of its length.
// A failure is not final: the tail is given up only when it has failed for three corner scales
// past its last good fit; that fit is committed and a new tail starts at its end with exactly
// that end tangent (G1). A settled corner ends a segment, and the next starts with a free
// tangent; a corner the tail cannot reach splits it at its worst sample rather than leave a stub
// before the corner; a join where even a tail of three samples or a few px cannot follow the G1
// tangent becomes a corner too (the turn was sharper than the corner scale shows). Committed
// segments never change, so what the animator sees only changes at the tip of the line.
//
// Why it is stable: a commit depends only on settled samples, and a settled sample's corner
// status, tangent and the samples around it never change as more samples arrive; which samples
// are tried, how far past a failure the tail looks and where it splits follow from those and the
// tail's own length. Everything is computed relative to the first sample, so enormous coordinates
// keep their precision. A tail holds at most fit::kMaxSegmentPoints samples, and giving one up
// replays at most the few dozen samples it looked ahead, so one sample costs O(that) at worst.
//
// Widths and opacities come from pressure through the pressure curve (a mouse or touch stroke
// has constant width) and are fitted per segment as 1D cubics over the same parameters.
#include <cstddef>
#include <vector>

#include "core/stroke/fit/corners.hpp"
#include "core/stroke/fit/fit_points.hpp"
#include "core/stroke/fit/segment_fit.hpp"
#include "core/stroke/fit_settings.hpp"
#include "core/stroke/sample.hpp"
#include "core/stroke/stabiliser.hpp"
#include "core/stroke/stroke_path.hpp"
#include "core/stroke/stroke_style.hpp"

namespace ink {

class OnlineFitter {
 public:
  OnlineFitter(FitSettings settings, PressureCurve pressure, Device device);

  /// Adds one sample (scene px). Non-finite positions are dropped; non-finite pressure becomes
  /// fit::kDefaultPressure (0.5) and pressure is clamped to 0..1; returns false if the sample was
  /// dropped. A sample at the position of the previous one is accepted but adds no point.
  bool add(const Sample& s);
  /// Ends the stroke: every remaining sample is committed. With the stabiliser on, the line is
  /// first extended to where the pen really lifted.
  void finish();

  /// Committed segments only (stable while drawing).
  const StrokePath& committed() const { return committed_; }
  /// Number of committed segments.
  std::size_t committedSegments() const { return committed_.segmentCount(); }
  /// Committed segments followed by the current fit of the open tail (what to draw now).
  StrokePath current() const;
  /// The same into `out`, whose arrays are reused: a caller drawing every frame allocates
  /// nothing once they are long enough (in wasm the copies and allocations were a fifth of the
  /// pen's pointer batch).
  void current(StrokePath& out) const;
  /// Samples accepted so far (after dropping bad ones), in order, as fitted: with the
  /// stabiliser on these are the smoothed positions (the caller keeps the raw ones).
  const std::vector<Sample>& samples() const { return samples_; }
  /// For each join between committed segments i and i+1: true if it is a corner (free
  /// tangents), false if it is smooth (G1).
  const std::vector<bool>& cornerJoins() const { return cornerJoins_; }
  const FitSettings& settings() const { return settings_; }
  Device device() const { return device_; }

 private:
  void accept(const Sample& s);
  void advance();
  std::size_t extendTo(std::size_t e);
  bool fitTail(std::size_t e, Vec2 startTangent, Vec2 endTangent);
  bool fitTailTo(std::size_t e);
  bool oneSidedAt(std::size_t e) const;
  bool splitBefore(std::size_t e);
  void commitGood(bool cornerAtEnd);
  Vec2 tailStartTangent() const;
  void appendFit(StrokePath& path, const fit::SegmentFit& f) const;
  void appendProvisional(StrokePath& path, std::size_t first, std::size_t last, Vec2 t0,
                         Vec2 t1) const;

  FitSettings settings_;
  PressureCurve pressure_;  // as the device has it (constant width without a pen)
  Device device_;
  std::vector<Sample> samples_;
  StrokePath committed_;
  std::vector<bool> cornerJoins_;

  Stabiliser stabiliser_;
  Sample lastRaw_;              // last accepted pen sample before smoothing
  fit::FitPoints pts_;
  fit::CornerDetector corners_;
  std::size_t tailStart_ = 0;   // point index where the open tail starts
  std::size_t advanced_ = 0;    // settled points the greedy commit has passed over
  std::size_t lastTried_ = 0;   // last point the tail was fitted to
  bool tailFree_ = true;        // tail start tangent free (stroke start or corner)
  Vec2 tailTangent_{1, 0};      // fixed start tangent otherwise (end tangent of the last commit)
  fit::SegmentFit good_;        // last fit of the tail within tolerance, ending at good_.last
  Vec2 goodEndTangent_{1, 0};
  bool hasGood_ = false;
  fit::SegmentFit trial_;       // scratch
  bool finished_ = false;
};

/// Whole-stroke (batch) fit of the same samples with the same tolerance: recursive Schneider.
/// The reference the online fitter's segment count is measured against.
StrokePath fitBatch(const std::vector<Sample>& samples, const FitSettings& settings,
                    const PressureCurve& pressure, Device device);

}  // namespace ink
