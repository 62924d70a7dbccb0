// Level-2 frame budget: one 30-bone character (a spine, two arms, two legs and a tail hanging
// from the pelvis) carrying 300 curves in 30 parts, every part bound (limb bones share their
// points with their parent near the joint), each part with extremes of its own at yaw 0 and 90
// beside four whole-model extremes; posed out of the picture plane and keyed so every frame
// differs. One FrameEvaluator::evaluate per run (budget 0.5 ms natively).
#include <algorithm>
#include <cmath>
#include <random>

#include "bench/harness.hpp"
#include "core/rig/bone_property.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/rig/bone_rotation.hpp"
#include "native_tests/support/wandering_stroke.hpp"

namespace {

using namespace ink;

constexpr int kBones = 30, kCurvesPerPart = 10;

// Chains from the pelvis: (first bone's direction in degrees, bones).
Skeleton character() {
  Skeleton sk;
  Bone pelvis;
  pelvis.id = "b0";
  pelvis.length = 40;
  sk.bones.push_back(pelvis);
  const std::pair<double, int> chains[] = {{-90, 6}, {-150, 5}, {-30, 5}, {110, 5}, {70, 5}, {0, 3}};
  for (const auto& [direction, count] : chains) {
    std::string parent = "b0";
    for (int k = 0; k < count; ++k) {
      Bone b;
      b.id = "b" + std::to_string(sk.bones.size());
      b.parentId = parent;
      b.length = 45 - 4 * k;
      b.head = k == 0 ? glm::dvec3{20, 0, 0} : glm::dvec3{sk.bones.back().length, 0, 0};
      b.rest = rotationFromAngles(0, 0, k == 0 ? direction : 8.0 * (k % 2 ? 1 : -1));
      sk.bones.push_back(b);
      parent = b.id;
    }
  }
  return sk;
}

DocumentModel riggedCharacter() {
  std::mt19937 rng(11);
  DocumentModel m = makeDocumentModel("m", "character");
  m.skeleton = character();
  const std::vector<BoneFrame> rest = restFrames(m.skeleton);
  std::vector<Stroke> base;
  for (int b = 0; b < kBones; ++b) {
    Part p;
    p.id = "p" + std::to_string(b);
    p.name = p.id;
    const glm::dvec3 mid = (rest[b].head + rest[b].tail) * 0.5;
    for (int c = 0; c < kCurvesPerPart; ++c) {
      Stroke s = test::wanderingStroke(rng, Vec2{mid.x, mid.y} + Vec2{c % 3 * 4.0 - 4, c / 3 * 3.0 - 6}, 3, 1, 4);
      s.id = "c" + std::to_string(b * kCurvesPerPart + c);
      p.curveIds.push_back(s.id);
      base.push_back(std::move(s));
    }
    m.parts.push_back(p);
    BoneBinding binding;
    binding.partId = p.id;
    binding.boneId = m.skeleton.bones[b].id;
    if (!m.skeleton.bones[b].parentId.empty() && m.skeleton.bones[b].parentId != "b0") {
      binding.secondBoneId = m.skeleton.bones[b].parentId;
      binding.weights = {{0, 0.5, 0.5}, {0.3, 1, 0}};
    }
    m.skeleton.bindings.push_back(binding);
  }
  std::uniform_real_distribution<double> shift(-6, 6);
  auto extreme = [&](std::string id, double yaw) {
    Extreme e;
    e.id = std::move(id);
    e.coords = {yaw, 0};
    for (const Stroke& s : base) {
      Stroke v = s;
      const Vec2 d{shift(rng), shift(rng)};
      for (Vec2& q : v.path.points) q += d;
      e.curves.push_back(std::move(v));
    }
    return e;
  };
  for (double yaw : {0.0, 90.0, 180.0, 270.0}) m.extremes.push_back(extreme("w" + std::to_string(int(yaw)), yaw));
  for (double yaw : {0.0, 90.0}) {
    Extreme e = extreme("parts" + std::to_string(int(yaw)), yaw);
    for (const Part& p : m.parts) e.partCoords.push_back({p.id, {yaw, 0}});
    m.extremes.push_back(std::move(e));
  }
  return m;
}

Track swing(std::string property, double v0, double v1) {
  Track t;
  t.target = {"i0", std::move(property)};
  Key a, b;
  a.frame = 0, a.value = v0;
  b.frame = 47, b.value = v1;
  t.keys = {a, b};
  return t;
}

static bench::Register frame("rig", [](std::vector<bench::Figure>& out) {
  const std::vector<DocumentModel> models = {riggedCharacter()};
  Scene scene;
  Instance inst;
  inst.id = "i0";
  inst.modelId = "m";
  inst.orientation = {25, 5, 0};
  for (int b = 1; b < kBones; ++b)
    setBonePose(inst, {"b" + std::to_string(b), 0, 10.0 + b % 7 * 5, b % 5 * 6.0 - 12});
  scene.instances = {inst};
  Timeline timeline;
  for (int b = 1; b < kBones; ++b) timeline.tracks.push_back(swing("bone:b" + std::to_string(b) + ".yaw", -40 + b, 50 - b));

  FrameEvaluator ev;
  auto build = bench::timeRuns([&] { ev.setModels(models); }, 200, 3);
  out.push_back({"rig.cache_build_30_parts", bench::median(build) / 1000.0, "ms",
                 "setModels of the 30-bone, 300-curve character: a cache per part and the whole-model one (median)"});
  std::size_t strokes = 0;
  int f = 0;
  ev.evaluate(scene, timeline, 0);
  auto runs = bench::timeRuns([&] { strokes = ev.evaluate(scene, timeline, f++ % 48).drawing.size(); }, 1000, 20);
  out.push_back({"rig.frame_30_bones_300_curves", bench::median(runs), "us",
                 "one FrameEvaluator::evaluate: 29 bone tracks, FK, 30 part views out of plane (23 with two-bone "
                 "weights), per-part in-betweens, depth order (median; " + std::to_string(strokes) + " strokes)"});
  std::vector<double> sorted = runs;
  std::sort(sorted.begin(), sorted.end());
  out.push_back({"rig.frame_30_bones_300_curves_p99", sorted[sorted.size() * 99 / 100], "us",
                 "99th percentile of the same frames"});
});

}  // namespace
