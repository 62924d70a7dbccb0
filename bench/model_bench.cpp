// In-betweening budget: one frame of a model with 200 curves (2,000 segments) and 8 extremes.
// The same kernel runs natively and as wasm under node (scripts/bench gives the ratio).
#include <algorithm>
#include <cmath>
#include <random>

#include "bench/harness.hpp"
#include "core/model/inbetween_cache.hpp"

namespace {

using namespace ink;

// One curve of `segments` cubics wandering from `start`, bent by `phase` (so every extreme
// draws it a little differently).
Stroke wanderingCurve(std::string id, Vec2 start, int segments, double phase, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> turn(-0.6, 0.6), length(10, 25);
  Stroke s;
  s.id = std::move(id);
  double heading = phase;
  Vec2 p = start;
  for (int k = 0; k < segments; ++k) {
    heading += turn(rng) + 0.05 * std::sin(phase + k);
    Vec2 dir{std::cos(heading), std::sin(heading)}, end = p + dir * length(rng);
    float w[4] = {2, 3, 4, 3}, a[4] = {1, 1, 1, 1};
    s.path.append({{p, p + (end - p) / 3.0 + Vec2{-dir.y, dir.x} * 2.0, end - (end - p) / 3.0, end}}, w, a);
    p = end;
  }
  return s;
}

// 8 extremes on a 4 x 2 grid of yaw x pitch; 200 curves of 10 segments, one in ten of them
// oversketched to 12 segments in half the extremes (so refinement has work to do), a few hidden.
Model syntheticModel() {
  Model m = makeModel("bench", "Bench");
  int e = 0;
  for (double pitch : {0.0, 30.0})
    for (double yaw : {0.0, 45.0, 90.0, 135.0}) {
      Extreme x{"e" + std::to_string(e), {yaw, pitch}, {}};
      for (int c = 0; c < 200; ++c) {
        int segments = (c % 10 == 0 && e % 2 == 1) ? 12 : 10;
        Vec2 start{double(c % 20) * 60 + yaw, double(c / 20) * 60 + pitch};
        x.curves.push_back(wanderingCurve("c" + std::to_string(c), start, segments, yaw * 0.01 + pitch * 0.02, unsigned(c)));
        x.curves.back().visible = !(c % 25 == 0 && yaw > 100);
      }
      m.extremes.push_back(std::move(x));
      ++e;
    }
  return m;
}

static bench::Register inbetweening("model", [](std::vector<bench::Figure>& out) {
  Model model = syntheticModel();
  InbetweenCache cache;
  auto builds = bench::timeRuns([&] { cache.build(model); }, 300, 3);
  out.push_back({"model.cache_build", bench::median(builds) / 1000.0, "ms", "InbetweenCache::build of 200 curves x 8 extremes (common segments, grid), median"});

  std::vector<Stroke> drawing;
  double yaw = 0;
  std::size_t segments = 0;
  cache.evaluate({0, 0}, drawing);  // the output's memory, as in an app that keeps it
  auto frames = bench::timeRuns([&] {
    yaw = std::fmod(yaw + 1.7, 135.0);
    cache.evaluate({yaw, 12.5}, drawing);
    segments = 0;
    for (const Stroke& s : drawing) segments += s.path.segmentCount();
  }, 400, 200);
  out.push_back({"model.inbetween_frame", bench::median(frames) / 1000.0, "ms", "one in-between of 200 curves (2,000 segments), 8 extremes, bilinear (4 corners), cache warm, median"});
  std::vector<double> sorted = frames;
  std::sort(sorted.begin(), sorted.end());
  out.push_back({"model.inbetween_frame_p99", sorted[sorted.size() * 99 / 100] / 1000.0, "ms", "99th percentile wall clock of the same (after one warm-up frame; on a loaded shared machine this is mostly preemption)"});
  out.push_back({"model.inbetween_segments", double(segments), "count", "segments in the last in-between (after refinement)"});

  model.blend = BlendMode::Smooth;
  cache.build(model);
  auto smooth = bench::timeRuns([&] {
    yaw = std::fmod(yaw + 1.7, 135.0);
    cache.evaluate({yaw, 12.5}, drawing);
  }, 300, 200);
  out.push_back({"model.inbetween_frame_smooth", bench::median(smooth) / 1000.0, "ms", "the same in Smooth mode (Catmull-Rom along yaw: up to 8 extremes), median"});

  auto convenience = bench::timeRuns([&] { drawing = inbetween(model, {30, 10}); }, 300, 3);
  out.push_back({"model.inbetween_uncached", bench::median(convenience) / 1000.0, "ms", "inbetween(model, coords): build + evaluate, median"});
});

}  // namespace
