// Faces (issue 13's budget): one frame of 50 faces, each 5 parts of 12 curves (60 curves), 3
// emotion channels active on 4 parts (a smile on the mouth, a squint on the eyes and pupils, raised
// brows), each face seen at a yaw between two drawn viewpoints. Budget <= 1 ms natively.
#include <algorithm>
#include <cmath>
#include <random>

#include "bench/harness.hpp"
#include "core/face/emotion_channels.hpp"
#include "core/frame/frame_evaluator.hpp"

namespace {

using namespace ink;

constexpr int kParts = 5, kCurvesPerPart = 12;
const char* const kPartNames[kParts] = {"mouth", "eyes", "pupils", "brows", "outline"};

StrokePath curvePath(std::mt19937& rng, Vec2 start) {
  std::uniform_real_distribution<double> step(3, 8), bend(-3, 3);
  StrokePath p;
  Vec2 at = start;
  for (int k = 0; k < 3; ++k) {
    const Vec2 d{step(rng), bend(rng)};
    const float ws[4] = {2, 2.5f, 2.5f, 2}, as[4] = {1, 1, 1, 1};
    p.append({{at, at + d / 3.0, at + 2.0 * d / 3.0, at + d}}, ws, as);
    at += d;
  }
  return p;
}

// Neutral faces at yaw 0, 45 and 90; each emotion at 100 % at each of them (12 extremes). An
// emotion moves its parts' curves; a turn shifts every curve.
DocumentModel faceModel() {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> where(-80, 80);
  DocumentModel m = makeDocumentModel("face", "face");
  const std::vector<std::vector<std::string>> emotions = {{"p0"}, {"p1", "p2"}, {"p3"}};
  for (std::size_t e = 0; e < emotions.size(); ++e)
    m.channels.push_back({"c" + std::to_string(e), "emotion " + std::to_string(e), ChannelKind::Custom, kNeutralDegree,
                          kFullDegree, kNeutralDegree, emotions[e]});
  std::vector<StrokePath> base;
  for (int p = 0; p < kParts; ++p) {
    Part part{"p" + std::to_string(p), kPartNames[p], {}};
    for (int c = 0; c < kCurvesPerPart; ++c) {
      part.curveIds.push_back("s" + std::to_string(p * kCurvesPerPart + c));
      base.push_back(curvePath(rng, {where(rng), where(rng)}));
    }
    m.parts.push_back(part);
  }
  int id = 0;
  for (double yaw : {0.0, 45.0, 90.0})
    for (int emotion = -1; emotion < int(emotions.size()); ++emotion) {
      Extreme x;
      x.id = "e" + std::to_string(id++);
      x.coords = {yaw, 0, 0, 0, 0};
      if (emotion >= 0) x.coords[2 + std::size_t(emotion)] = kFullDegree;
      for (int p = 0; p < kParts; ++p)
        for (int c = 0; c < kCurvesPerPart; ++c) {
          Stroke s;
          s.id = "s" + std::to_string(p * kCurvesPerPart + c);
          s.path = base[std::size_t(p * kCurvesPerPart + c)];
          const bool moves = emotion >= 0 && std::find(emotions[std::size_t(emotion)].begin(),
                                                       emotions[std::size_t(emotion)].end(),
                                                       "p" + std::to_string(p)) != emotions[std::size_t(emotion)].end();
          for (Vec2& q : s.path.points) q += Vec2{yaw / 3, moves ? -6.0 - c % 3 : 0.0};
          x.curves.push_back(std::move(s));
        }
      m.extremes.push_back(std::move(x));
    }
  return m;
}

static bench::Register faces("face", [](std::vector<bench::Figure>& out) {
  const std::vector<DocumentModel> models = {faceModel()};
  Scene scene;
  for (int i = 0; i < 50; ++i) {
    Instance inst;
    inst.id = "i" + std::to_string(i);
    inst.modelId = "face";
    inst.position = {(i % 10 - 4.5) * 300, (i / 10 - 2) * 300.0, 2000};
    inst.orientation.yaw = 10 + (i % 7) * 4;  // between the yaw-0 and yaw-45 drawings
    inst.values = {{"channel:c0", 60}, {"channel:c1", 30 + i % 5}, {"channel:c2", 45}};
    scene.instances.push_back(inst);
  }
  scene.camera.position = {0, 0, -1000};
  Timeline still;
  FrameEvaluator ev;
  auto build = bench::timeRuns([&] { ev.setModels(models); }, 100, 3);
  out.push_back({"face.cache_build_60_curves", bench::median(build), "us",
                 "ExpressionCache of a 5-part, 60-curve face with 3 emotion channels, 12 extremes (median)"});
  std::size_t strokes = 0, drawn = 0;
  ev.evaluate(scene, still, 0);
  auto runs = bench::timeRuns([&] {
    const EvaluatedFrame& e = ev.evaluate(scene, still, 0);
    strokes = e.drawing.size();
    drawn = e.instances.size();
  }, 500, 20);
  out.push_back({"face.frame_50_faces", bench::median(runs) / 1000.0, "ms",
                 "50 faces x 60 curves, 3 emotion channels active on 4 parts, yaw between viewpoints; FrameEvaluator "
                 "(budget <= 1 ms; median; " + std::to_string(drawn) + " drawn, " + std::to_string(strokes) + " strokes)"});
  // The same faces with every emotion at 0: the base drawing alone, for comparison.
  Scene neutral = scene;
  for (Instance& i : neutral.instances) i.values.clear();
  auto plain = bench::timeRuns([&] { ev.evaluate(neutral, still, 0); }, 300, 20);
  out.push_back({"face.frame_50_neutral_faces", bench::median(plain) / 1000.0, "ms",
                 "the same 50 faces with no emotion active (the base drawing only; median)"});
});

}  // namespace
