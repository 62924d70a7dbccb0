// Brush budgets (issue 6): dab generation for 500 brush strokes per frame, and the core's work
// per frame while painting a 2,000-sample airbrush stroke live (fitting not counted: that is
// fitting_bench's; here the flow from the held samples and the dabs of the live stroke).
#include <cmath>
#include <random>

#include "bench/harness.hpp"
#include "core/brush/dab.hpp"
#include "core/stroke/online_fitter.hpp"
#include "native_tests/support/wandering_stroke.hpp"

namespace {

using namespace ink;

// A wandering brush stroke of `segments` cubics of 8-30 px, diameters wMin..wMax.
Stroke brushStroke(std::mt19937& rng, Vec2 start, int segments, BrushKind kind, double wMin, double wMax) {
  std::uint32_t seed = std::uint32_t(rng());
  Stroke s = test::wanderingStroke(rng, start, segments, wMin, wMax, 0.9f);
  s.style.brush.kind = kind;
  s.style.brush.seed = seed;
  s.style.brush.jitter = 0.2f;
  return s;
}

void strokesPerFrame(std::vector<bench::Figure>& out, const char* name, double wMin, double wMax, const char* what) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> x(0, 4000), y(0, 3000);
  std::uniform_int_distribution<int> segments(8, 20);
  std::vector<Stroke> strokes;
  for (int i = 0; i < 500; ++i)
    strokes.push_back(brushStroke(rng, {x(rng), y(rng)}, segments(rng), i % 2 ? BrushKind::Air : BrushKind::Paint, wMin, wMax));
  std::vector<Dab> dabs;
  auto runs = bench::timeRuns([&] {
    dabs.clear();
    for (const Stroke& s : strokes) appendDabs(s, dabs);
  }, 300, 5);
  out.push_back({std::string("brush.dabs_500_strokes") + name, bench::median(runs) / 1000.0, "ms",
                 std::string("dab generation for 500 paint/air strokes of 8-20 cubics (") + what + "), median"});
  out.push_back({std::string("brush.dabs_500_strokes") + name + "_count", double(dabs.size()), "count", "dabs per frame of the same"});
}

static bench::Register dabs500("brush", [](std::vector<bench::Figure>& out) {
  strokesPerFrame(out, "", 8, 24, "diameters 8-24 px");
  strokesPerFrame(out, "_fine", 2, 8, "diameters 2-8 px, the solid pen's widths: 4x the dabs");
});

// 2,000 airbrush samples at 200 Hz: moving, then resting a second now and then (flow builds).
std::vector<Sample> airbrushSamples() {
  std::vector<Sample> v;
  double x = 100, y = 100, heading = 0;
  for (int i = 0; i < 2000; ++i) {
    bool resting = (i / 200) % 2 == 1 && i % 200 < 150;
    if (!resting) {
      heading += 0.02 * std::sin(i * 0.013);
      x += 1.5 * std::cos(heading), y += 1.5 * std::sin(heading);
    }
    v.push_back({x + (resting ? 0.2 * std::sin(i) : 0), y, 0.3f + 0.4f * float(i % 97) / 97, 0, 0, 5.0 * i});
  }
  return v;
}

static bench::Register live("brush", [](std::vector<bench::Figure>& out) {
  std::vector<Sample> samples = airbrushSamples();
  Stroke live;
  live.style.brush.kind = BrushKind::Air;
  live.style.brush.seed = 1;
  live.style.pressure.maxWidth = 16;
  OnlineFitter fitter(FitSettings{}, live.style.pressure, Device::Pen);
  std::vector<Sample> raw;
  std::vector<Dab> dabs;
  std::vector<double> frames;
  for (std::size_t i = 0; i < samples.size(); i += 4) {  // 4 samples per 60 Hz frame
    for (std::size_t k = i; k < std::min(i + 4, samples.size()); ++k)
      if (fitter.add(samples[k])) raw.push_back(samples[k]);
    live.path = fitter.current();
    double t0 = bench::nowMicros();
    live.flow = flowFromSamples(raw, live.path, live.style);
    dabs.clear();
    appendDabs(live, dabs);
    frames.push_back(bench::nowMicros() - t0);
  }
  std::size_t lastFlow = live.flow.size(), lastDabs = dabs.size();
  auto full = bench::timeRuns([&] {
    live.flow = flowFromSamples(raw, live.path, live.style);
    dabs.clear();
    appendDabs(live, dabs);
  }, 200, 5);
  out.push_back({"brush.live_airbrush_frame", bench::mean(frames), "us", "core work per frame painting a 2,000-sample airbrush stroke (flow from the held samples + every dab of the live stroke), mean over the stroke"});
  out.push_back({"brush.live_airbrush_frame_max", bench::maxOf(frames), "us", "worst frame of the same"});
  out.push_back({"brush.live_airbrush_full", bench::median(full), "us", "the same work at 2,000 samples (the last frame), median"});
  out.push_back({"brush.live_airbrush_dabs", double(lastDabs), "count", "dabs of that stroke, " + std::to_string(lastFlow) + " of them flow"});
});

}  // namespace
