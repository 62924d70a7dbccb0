// Online fitting budgets: mean and worst time per sample on 2,000-sample strokes (one add() per
// sample, current() once per 4 samples as an animation frame would), and the economy of the
// online fit against the whole-stroke batch fit on the recorded corpus.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench/harness.hpp"
#include "core/stroke/online_fitter.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink::bench {

namespace {

constexpr int kSamplesPerFrame = 4;  // a 240 Hz pen at 60 frames per second

struct Timing {
  double meanPerSample = 0;  // us
  double worstSample = 0;    // us: the slowest add() (plus the frame's current() if due)
};

// Several passes; the worst sample is the median over passes of each pass's worst, so one
// preemption by the OS does not pass for the fitter's worst case.
Timing timeOnline(const std::vector<Sample>& samples, int passes = 7) {
  std::vector<double> means, worsts;
  double sink = 0;
  for (int pass = 0; pass < passes; ++pass) {
    OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
    double worst = 0, total = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      double t0 = nowMicros();
      fitter.add(samples[i]);
      if ((i + 1) % kSamplesPerFrame == 0) sink += double(fitter.current().points.size());
      double dt = nowMicros() - t0;
      total += dt;
      worst = std::max(worst, dt);
    }
    double t0 = nowMicros();
    fitter.finish();
    total += nowMicros() - t0;
    means.push_back(total / double(samples.size()));
    worsts.push_back(worst);
  }
  if (sink < 0) std::printf("%g\n", sink);
  return {median(means), median(worsts)};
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

Register online("fit.online", [](std::vector<Figure>& out) {
  Timing t = timeOnline(test::longStroke(2000));
  out.push_back({"fit.online.long2000.mean_per_sample", t.meanPerSample, "us",
                 "longStroke(2000), add() per sample + current() per 4 samples"});
  out.push_back({"fit.online.long2000.worst_sample", t.worstSample, "us",
                 "slowest single add() (+ frame current()), median of 7 passes"});
  for (const auto& name : test::drawnStrokeNames()) {
    Timing c = timeOnline(repeatedTo(test::corpus().at(name), 2000));
    out.push_back({"fit.online." + name + ".mean_per_sample", c.meanPerSample, "us",
                   "corpus stroke repeated to 2000 samples"});
    out.push_back({"fit.online." + name + ".worst_sample", c.worstSample, "us",
                   "slowest single add() (+ frame current())"});
  }
});

Register economy("fit.economy", [](std::vector<Figure>& out) {
  for (const auto& name : test::drawnStrokeNames()) {
    const auto& samples = test::corpus().at(name);
    OnlineFitter fitter(FitSettings{}, PressureCurve{}, Device::Pen);
    for (const Sample& s : samples) fitter.add(s);
    fitter.finish();
    std::size_t batch = fitBatch(samples, FitSettings{}, PressureCurve{}, Device::Pen).segmentCount();
    out.push_back({"fit.economy." + name, double(fitter.committedSegments()) / double(batch),
                   "ratio", "online/batch segment count at tolerance 1 (budget <= 1.25)"});
  }
});

}  // namespace

}  // namespace ink::bench
