// Frame evaluation budget: 100 instances of a 200-curve model (2,000 segments, 8 extremes) in
// one scene, with a camera move: tracks, view angles, in-betweens and placement per frame.
#include <algorithm>
#include <cmath>
#include <random>

#include "bench/harness.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/anim/rotation.hpp"

namespace {

using namespace ink;

// One curve of `segments` cubics wandering from `start`; `wobble` shifts it per extreme.
StrokePath wanderingPath(std::mt19937& rng, Vec2 start, int segments) {
  std::uniform_real_distribution<double> turn(-0.8, 0.8), length(4, 12), width(1, 5);
  StrokePath p;
  double heading = std::uniform_real_distribution<double>(0, 6.283)(rng);
  Vec2 at = start;
  for (int k = 0; k < segments; ++k) {
    heading += turn(rng);
    const Vec2 dir{std::cos(heading), std::sin(heading)};
    const double len = length(rng);
    const float w0 = float(width(rng)), w1 = float(width(rng));
    const float ws[4] = {w0, w0, w1, w1}, as[4] = {1, 1, 1, 1};
    p.append({{at, at + dir * (len / 3), at + dir * (2 * len / 3), at + dir * len}}, ws, as);
    at += dir * len;
  }
  return p;
}

// 200 curves of 10 segments; 8 extremes on a grid yaw {0, 90, 180, 270} × pitch {0, 45}, each
// extreme the same curves displaced and with a few hidden.
DocumentModel syntheticModel() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(-150, 150), shift(-20, 20);
  DocumentModel m = makeDocumentModel("m", "crowd member");
  std::vector<StrokePath> base;
  for (int c = 0; c < 200; ++c) base.push_back(wanderingPath(rng, {where(rng), where(rng)}, 10));
  int e = 0;
  for (double yaw : {0.0, 90.0, 180.0, 270.0})
    for (double pitch : {0.0, 45.0}) {
      Extreme x;
      x.id = "e" + std::to_string(e++);
      x.coords = {yaw, pitch};
      for (int c = 0; c < 200; ++c) {
        Stroke s;
        s.id = "c" + std::to_string(c);
        s.path = base[std::size_t(c)];
        const Vec2 d{shift(rng), shift(rng)};
        for (Vec2& q : s.path.points) q += d;
        s.visible = (c + e) % 17 != 0;
        x.curves.push_back(std::move(s));
      }
      m.extremes.push_back(std::move(x));
    }
  return m;
}

Track linear(std::string object, std::string property, double v0, double v1, double last) {
  Track t;
  t.target = {std::move(object), std::move(property)};
  Key a, b;
  a.frame = 0, a.value = v0;
  b.frame = last, b.value = v1;
  t.keys = {a, b};
  return t;
}

// 100 instances on a 10 × 10 floor, each turned differently; the camera swings around them.
void syntheticScene(Scene& scene, Timeline& timeline) {
  for (int i = 0; i < 100; ++i) {
    Instance inst;
    inst.id = "i" + std::to_string(i);
    inst.modelId = "m";
    inst.position = {(i % 10 - 4.5) * 400, 0, (i / 10) * 400.0};
    inst.orientation.yaw = i * 37.0;
    scene.instances.push_back(inst);
  }
  timeline.frameCount = 96;
  const glm::dvec3 centre{0, 0, 1800};
  const glm::dvec3 end = centre + rotationOf({-120, -30, 0}) * glm::dvec3{0, 0, -6000};
  timeline.tracks = {linear("camera", "yaw", 0, -120, 95), linear("camera", "pitch", 0, -30, 95),
                     linear("camera", "position.x", 0, end.x, 95),
                     linear("camera", "position.y", 0, end.y, 95),
                     linear("camera", "position.z", -4200, end.z, 95)};
  for (int i = 0; i < 100; i += 3) timeline.tracks.push_back(linear("i" + std::to_string(i), "yaw", i, i + 200, 95));
}

static bench::Register frame("anim", [](std::vector<bench::Figure>& out) {
  const std::vector<DocumentModel> models = {syntheticModel()};
  Scene scene;
  Timeline timeline;
  syntheticScene(scene, timeline);

  FrameEvaluator ev;
  auto build = bench::timeRuns([&] { ev.setModels(models); }, 200, 3);
  out.push_back({"anim.cache_build_200_curves", bench::median(build), "us",
                 "InbetweenCache of a 200-curve, 8-extreme model (common segments; once per model edit; median)"});

  // The first frame allocates every output stroke; later ones reuse them.
  const double firstStart = bench::nowMicros();
  ev.evaluate(scene, timeline, 0);
  out.push_back({"anim.first_frame_100_instances", (bench::nowMicros() - firstStart) / 1000.0, "ms",
                 "the first frame after setModels (allocates the 20,000 output strokes)"});

  int f = 0;
  std::size_t strokes = 0, poses = 0;
  auto runs = bench::timeRuns([&] {
    const EvaluatedFrame& e = ev.evaluate(scene, timeline, f++ % 96);
    strokes = e.drawing.size();
    poses = e.instances.size();
  }, 1000, 10);
  out.push_back({"anim.frame_100_instances", bench::median(runs) / 1000.0, "ms",
                 "100 instances x 200 curves (2,000 segments, 8 extremes), camera move: tracks, angles, "
                 "in-betweens, placement; FrameEvaluator (median over frames; " +
                     std::to_string(poses) + " drawn, " + std::to_string(strokes) + " strokes)"});
  std::vector<double> sorted = runs;
  std::sort(sorted.begin(), sorted.end());
  out.push_back({"anim.frame_100_instances_p99", sorted[sorted.size() * 99 / 100] / 1000.0, "ms",
                 "99th percentile of the same frames"});
  out.push_back({"anim.frame_100_instances_max", bench::maxOf(runs) / 1000.0, "ms",
                 "slowest frame of the same runs (after the first)"});

  // One instance alone, for the per-model budget (<= 0.3 ms natively).
  Scene single;
  single.instances = {scene.instances[0]};
  single.instances[0].position = {0, 0, 0};
  single.instances[0].orientation = {37, 10, 0};  // between extremes: a four-corner blend
  Timeline still;
  auto one = bench::timeRuns([&] { ev.evaluate(single, still, 0); }, 300, 10);
  out.push_back({"anim.frame_1_instance", bench::median(one), "us",
                 "the same model, one instance between extremes (4-corner blend; median)"});

  // For comparison: placing 100 finished in-betweens as a separate copy (points, widths, style),
  // which FrameEvaluator avoids by placing each point as the blend writes it.
  InbetweenCache cache;
  cache.build(models[0]);
  std::vector<Stroke> drawing, placed;
  cache.evaluate({37, 10}, drawing);
  auto place = bench::timeRuns([&] {
    placed.resize(drawing.size() * 100);
    for (std::size_t i = 0; i < 100; ++i)
      placeDrawingInto(drawing, {{double(i), 0}, 0.9, 3, 1000}, placed, i * drawing.size());
  }, 300, 5);
  out.push_back({"anim.place_100_instances", bench::median(place) / 1000.0, "ms",
                 "placeDrawingInto alone of 100 in-betweens of 200 curves, a separate copy (not in the frame; median)"});
});

}  // namespace
