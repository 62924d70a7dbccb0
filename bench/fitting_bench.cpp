// Online fitting budgets: mean and worst time per sample on 2,000-sample strokes (one add() per
// sample, current() once per 4 samples as an animation frame would), and the economy of the
// online fit against the whole-stroke batch fit on the recorded corpus and on corner-heavy and
// noisy strokes (lettering, zig-zags, stars, hatching), at the brush panel's tolerances.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/harness.hpp"
#include "core/stroke/online_fitter.hpp"
#include "native_tests/support/corner_strokes.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink::bench {

namespace {

constexpr int kSamplesPerFrame = 4;  // a 240 Hz pen at 60 frames per second

struct Timing {
  double meanPerSample = 0;  // us, median over passes timed whole
  double bestMean = 0;       // us, the fastest of those passes (the machine's least disturbed run)
  double clockedMean = 0;    // us, median over passes timed sample by sample (clock reads included)
  double worstSample = 0;    // us: the slowest add() (plus the frame's current() if due)
};

// One pass: add() per sample, current() once per frame, finish(). `clock` is called around
// every sample with its index (samples.size() for finish()).
template <class Clock>
double onePass(const std::vector<Sample>& samples, Clock&& clock) {
  OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
  double sink = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    clock(i, true);
    fitter.add(samples[i]);
    if ((i + 1) % kSamplesPerFrame == 0) sink += double(fitter.current().points.size());
    clock(i, false);
  }
  clock(samples.size(), true);
  fitter.finish();
  clock(samples.size(), false);
  return sink;
}

// Several passes over the same samples. The fitter is deterministic, so sample i costs the same
// work in every pass: its time is the minimum over passes, which filters out the moments the OS
// took the core away (on a loaded machine nearly every pass has one). The mean is the median of
// the means of passes timed whole: a clock read costs 0.2 us natively here and about twice that
// in wasm (a call out to JavaScript), as much as a third of the fitter's own time per sample, so
// the passes timed sample by sample give the worst sample only (and their mean for reference).
Timing timeOnline(const std::vector<Sample>& samples, int passes = 15) {
  std::vector<double> means, clocked, best(samples.size() + 1, 1e300);
  double sink = 0;
  for (int pass = 0; pass < passes; ++pass) {
    double total = 0, t0 = 0;
    sink += onePass(samples, [&](std::size_t i, bool start) {
      if (start) {
        t0 = nowMicros();
        return;
      }
      double dt = nowMicros() - t0;
      total += dt;
      best[i] = std::min(best[i], dt);
    });
    clocked.push_back(total / double(samples.size()));
    double w0 = nowMicros();
    sink += onePass(samples, [](std::size_t, bool) {});
    means.push_back((nowMicros() - w0) / double(samples.size()));
  }
  if (sink < 0) std::printf("%g\n", sink);
  return {median(means), *std::min_element(means.begin(), means.end()), median(clocked), maxOf(best)};
}

// A corpus stroke repeated (shifted along) until it has about n samples.
std::vector<Sample> repeatedTo(const std::vector<Sample>& stroke, std::size_t n) {
  std::vector<Sample> out;
  double shift = 0;
  while (out.size() < n) {
    for (const Sample& s : stroke) {
      Sample t = s;
      t.x += shift;
      t.time = 4.0 * double(out.size());
      out.push_back(t);
      if (out.size() == n) break;
    }
    shift += 1000.0;
  }
  return out;
}

const std::vector<Sample>& cornerStroke(const std::string& name) {
  for (const auto& stroke : test::cornerStrokes())
    if (stroke.name == name) return stroke.samples;
  static const std::vector<Sample> none;
  return none;
}

Register online("fit.online", [](std::vector<Figure>& out) {
  Timing t = timeOnline(test::longStroke(2000));
  out.push_back({"fit.online.long2000.mean_per_sample", t.meanPerSample, "us",
                 "longStroke(2000), add() per sample + current() per 4 samples"});
  out.push_back({"fit.online.long2000.mean_per_sample_best_pass", t.bestMean, "us",
                 "the same, fastest of 15 passes (least disturbed by other processes)"});
  {
    // What one clock read costs here (the per-sample timing pays about one per sample).
    constexpr int kReads = 20000;
    double sum = 0, c0 = nowMicros();
    for (int k = 0; k < kReads; ++k) sum += nowMicros();
    double each = (nowMicros() - c0) / kReads;
    if (sum < 0) std::printf("%g\n", sum);
    out.push_back({"fit.online.clock_read", each, "us", "one bench::nowMicros() call"});
  }
  out.push_back({"fit.online.long2000.mean_per_sample_clocked", t.clockedMean, "us",
                 "the same timed sample by sample, two clock reads per sample included (the figure before 2026-12-25)"});
  out.push_back({"fit.online.long2000.worst_sample", t.worstSample, "us",
                 "slowest single add() (+ frame current(), or finish()), min over 15 passes"});
  for (const auto& name : test::drawnStrokeNames()) {
    Timing c = timeOnline(repeatedTo(test::corpus().at(name), 2000));
    out.push_back({"fit.online." + name + ".mean_per_sample", c.meanPerSample, "us",
                   "corpus stroke repeated to 2000 samples"});
    out.push_back({"fit.online." + name + ".worst_sample", c.worstSample, "us",
                   "slowest single add() (+ frame current(), or finish())"});
  }
  for (const char* name : {"zigzagNoisy", "W", "starNoisy", "hatchingNoisy"}) {
    Timing c = timeOnline(repeatedTo(cornerStroke(name), 2000));
    out.push_back({std::string("fit.online.") + name + ".mean_per_sample", c.meanPerSample, "us",
                   "corner stroke (test::cornerStrokes) repeated to 2000 samples"});
    out.push_back({std::string("fit.online.") + name + ".worst_sample", c.worstSample, "us",
                   "slowest single add() (+ frame current(), or finish())"});
  }
});

Register economy("fit.economy", [](std::vector<Figure>& out) {
  auto ratio = [](const std::vector<Sample>& samples, double tolerance) {
    FitSettings settings;
    settings.tolerance = tolerance;
    OnlineFitter fitter(settings, PressureCurve{}, Device::Pen);
    for (const Sample& s : samples) fitter.add(s);
    fitter.finish();
    std::size_t batch = fitBatch(samples, settings, PressureCurve{}, Device::Pen).segmentCount();
    return double(fitter.committedSegments()) / double(batch);
  };
  for (const auto& name : test::drawnStrokeNames())
    out.push_back({"fit.economy." + name, ratio(test::corpus().at(name), 1.0), "ratio",
                   "online/batch segment count at tolerance 1 (budget <= 1.25)"});
  for (const auto& stroke : test::cornerStrokes())
    out.push_back({"fit.economy.sharp." + stroke.name, ratio(stroke.samples, 1.0), "ratio",
                   "the same, corner stroke (test::cornerStrokes) at tolerance 1"});
  // Over the brush panel's slider, 0.1 (min) .. 5 (max) px: the worst and the mean ratio of the
  // corner strokes.
  for (double tolerance : {0.1, 0.25, 0.5, 1.0, 2.0, 3.5, 5.0}) {
    double worst = 0, sum = 0;
    for (const auto& stroke : test::cornerStrokes()) {
      double r = ratio(stroke.samples, tolerance);
      worst = std::max(worst, r);
      sum += r;
    }
    char tol[16];
    std::snprintf(tol, sizeof tol, "%g", tolerance);
    std::string at = std::string("at tolerance ") + tol + " (budget <= 1.25)";
    out.push_back({std::string("fit.economy.sharp.worst.tol") + tol, worst, "ratio",
                   "worst online/batch ratio of the corner strokes " + at});
    out.push_back({std::string("fit.economy.sharp.mean.tol") + tol,
                   sum / double(test::cornerStrokes().size()), "ratio",
                   "mean online/batch ratio of the corner strokes " + at});
  }
});

}  // namespace

}  // namespace ink::bench
