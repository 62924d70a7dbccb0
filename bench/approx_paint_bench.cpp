// Issue 14's frame budget: one frame of a model with 20,000 painted particles between two
// extremes <= 1 ms native, wasm <= 1.5x. FrameEvaluator::evaluate of one instance of a model of
// 24 curves and a ball painted with 100 strokes of 200 particles each (half of them on curves,
// half on top), its two extremes turning the ball 60 degrees; frames of a running turn, so every
// frame blends new weights (as in playback). The model's curves are in-betweened as usual.
#include <cmath>

#include "bench/harness.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "native_tests/approx/paint_fixtures.hpp"

namespace {

using namespace ink;

Stroke wave(int c, double phase) {
  Stroke s;
  s.id = "c" + std::to_string(c);
  const float w[4] = {2, 3, 3, 2}, a[4] = {1, 1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const double x0 = -80 + 40 * k, y = -60 + 5 * c;
    s.path.append({{Vec2{x0, y}, Vec2{x0 + 13, y - 8 * std::sin(phase + c)}, Vec2{x0 + 27, y + 8 * std::cos(phase)}, Vec2{x0 + 40, y}}}, w,
                  a);
  }
  return s;
}

DocumentModel paintedBall() {
  DocumentModel m = makeDocumentModel("ball", "painted ball");
  Channel turn;
  turn.id = "turn", turn.name = "turn", turn.min = 0, turn.max = 1;
  m.channels.push_back(turn);
  for (int e = 0; e < 2; ++e) {
    Extreme x;
    x.id = "e" + std::to_string(e);
    x.coords = {0, 0, double(e)};
    for (int c = 0; c < 24; ++c) x.curves.push_back(wave(c, e * 0.7));
    m.extremes.push_back(x);
  }
  m.approx.objects = {paint_test::ellipseObject("ball", {0, 0}, 100, 100)};
  m.approx.poses = {paint_test::poseOf("e0", Transform3{}), paint_test::poseOf("e1", paint_test::turnedBy(60, 10))};
  // Particles spread over the front by a golden-angle spiral, each stroke a run of neighbours.
  std::size_t k = 0;
  for (int s = 0; s < 100; ++s) {
    PaintStroke p;
    p.id = "p" + std::to_string(s);
    p.primitive = s % 2 ? "c" + std::to_string(s % 24) : "";
    p.style.brush.kind = s % 3 ? BrushKind::Paint : BrushKind::Air;
    for (int i = 0; i < 200; ++i, ++k) {
      const double r = 95 * std::sqrt((double(k) + 0.5) / 20'000), t = 2.39996323 * double(k);
      const double x = r * std::cos(t), y = r * std::sin(t), z = -std::sqrt(100.0 * 100.0 - x * x - y * y);
      SurfaceParticle q;
      q.position = glm::vec3(x, y, z);
      q.normal = glm::vec3(x / 100, y / 100, z / 100);
      q.radius = 1.5f;
      q.opacity = 0.8f;
      q.angle = float(t);
      p.particles.push_back(q);
    }
    m.approx.paint.push_back(p);
  }
  return m;
}

static bench::Register frame20k("approx/frame_20k", [](std::vector<bench::Figure>& out) {
  const std::vector<DocumentModel> models{paintedBall()};
  Scene scene;
  Instance i;
  i.id = "i1", i.modelId = "ball";
  scene.instances = {i};
  Timeline timeline;
  timeline.frameCount = 240;
  Track t;
  t.target = {"i1", "channel:turn"};
  Key k0, k1;
  k0.frame = 0, k0.value = 0;
  k1.frame = 239, k1.value = 1;
  t.keys = {k0, k1};
  timeline.tracks = {t};
  FrameEvaluator evaluator;
  const double build = bench::median(bench::timeRuns([&] { evaluator = FrameEvaluator{}; evaluator.setModels(models); }, 200, 3));
  std::size_t dabs = 0, strokes = 0;
  int frame = 0;
  const auto one = [&] {
    const EvaluatedFrame& f = evaluator.evaluate(scene, timeline, frame++ % 240);
    strokes = f.drawing.size();
    dabs = 0;
    for (const Stroke& s : f.drawing) dabs += s.paintDabs.size();
  };
  for (int k = 0; k < 24; ++k) one();  // a second of playback first: memory warm
  const auto runs = bench::timeRuns(one, 400, 50);
  out.push_back({"approx.frame_20k", bench::median(runs) / 1000, "ms",
                 "one frame: 24 curves in-betweened, 100 paint strokes of 200 particles blended and placed (" +
                     std::to_string(dabs) + " dabs, " + std::to_string(strokes) + " strokes), median (budget 1 ms native)"});
  out.push_back({"approx.frame_20k_set_models", build / 1000, "ms",
                 "setModels of that model: its ball built and the paint placed in both extremes, median"});
});

}  // namespace
