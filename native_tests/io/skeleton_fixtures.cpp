#include "skeleton_fixtures.hpp"

#include <glm/gtc/quaternion.hpp>

#include "io_fixtures.hpp"

namespace ink::test {

namespace {
Stroke looseCurve(double x) {
  Stroke s;
  s.fit.fitterVersion = 1;  // written into the example files by fitter 1, as the other strokes
  s.id = "s33";
  for (int i = 0; i <= 3; ++i) {
    s.path.points.push_back({x + 2.5 * i, 40 - 0.5 * i});
    s.path.widths.push_back(2.0f);
    s.path.alphas.push_back(1.0f);
  }
  return s;
}

// A rotation about a tilted axis: components with every bit of a double in use.
glm::dquat tilted(double radians, glm::dvec3 axis) { return glm::angleAxis(radians, glm::normalize(axis)); }
}  // namespace

Document riggedDocument() {
  Document d = levelThreeDocument();
  d.name = "head turn, rigged";
  DocumentModel& m = d.models[0];
  for (std::size_t e = 0; e < m.extremes.size(); ++e) m.extremes[e].curves.push_back(looseCurve(60 + double(e)));
  Extreme forParts = m.extremes[0];
  forParts.id = "e37";
  forParts.partCoords = {{"p5", {45, 10, 0, 0}}, {"p6", {45, 10, 0.5, -0.25}}};
  m.extremes.push_back(forParts);

  Skeleton& s = m.skeleton;
  Bone spine{"b30", "spine", "", {100, 200.5, -12.25}, tilted(0.7, {0.3, 1, 0.2}), 80, {}};
  Bone neck{"b31", "neck", "b30", {80, 0, 0}, tilted(-1.1, {1, -0.5, 2}), 40.5, {true, -45, 60, -30, 30, -10, 10}};
  Bone jaw{"b32", "jaw \xE2\x80\x94 lower", "b31", {40.5, 0, 0}, glm::dquat(1, 0, 0, 0), 20.25, {}};
  s.bones = {spine, neck, jaw};
  s.bindings.push_back({"p5", "", "b31", "", {}});
  s.bindings.push_back({"p6", "", "b31", "b32", {{0, 1, 0}, {0.5, 0.75, 0.25}, {0.875, 0.125, 0.875}, {1, 0, 1}}});
  s.bindings.push_back({"", "s33", "b30", "", {}});
  OrderOverride byExtreme;
  byExtreme.id = "o34";
  byExtreme.kind = OrderOverrideKind::ExtremeOrder;
  byExtreme.extremeId = "e8";
  OrderOverride overYaw{"o35", OrderOverrideKind::InFront, "", "p6", "p5", "yaw", 300, 60};
  OrderOverride overFrames{"o36", OrderOverrideKind::InFront, "", "p5", "p6", "", 10, 20.5};
  s.overrides = {byExtreme, overYaw, overFrames};

  setBonePoses(d.scene.instances[0], {{"b31", 12.5, -7.25, 3}, {"b32", 0, 20, 0}});
  using K = KeyInterpolation;
  d.timeline.tracks.push_back({{"i16", "bone:b31.yaw"}, {Key{0, 0, K::Linear, 0, 0, 0}, Key{12, 35.5, K::EaseInOut, 0, 0, 0}}});
  d.timeline.tracks.push_back({{"i16", "bone:b32.pitch"}, {Key{6, -15, K::Hold, 0, 0, 0}}});
  d.timeline.tracks.push_back({{"i16", "bone:b30.roll"}, {Key{0, 90, K::KochanekBartels, 0.5, 0, -0.25}}});
  d.nextId = 38;
  return d;
}

Document outputDocument() {
  Document d = riggedDocument();
  d.name = "head turn, square and transparent";
  d.scene.camera.output = {1080, 1080, OutputBackground::Transparent, false};
  return d;
}

Document tiltDocument() {
  Document d = outputDocument();
  d.name = "head turn, painted leaning";
  for (Stroke& s : d.strokes) {
    if (s.id != "s21") continue;
    s.style.brush.tiltTurns = true;
    s.style.brush.tiltStretch = 0.625f;
    s.lean = {0.5f, 0, 0.25f, -0.5f, 0, 0.875f};
  }
  d.models[0].extremes[1].curves[1].style.brush.tiltTurns = true;
  return d;
}

Document groupLimitsDocument() {
  Document d = tiltDocument();
  d.name = "head turn, jaw limited";
  for (PointGroup& g : d.models[0].groups)
    if (g.id == "g27") g.limits = {true, -10.5, 35};
  for (PointGroup& g : d.groups)
    if (g.id == "g25") g.limits = {false, -90, 120.125};
  return d;
}

}  // namespace ink::test
