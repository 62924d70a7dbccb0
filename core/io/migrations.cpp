#include "core/io/migrations.hpp"

#include "core/anim/track_property.hpp"
#include "core/group/group_property.hpp"
#include "core/io/migration_6_to_7.hpp"

namespace ink::io {

namespace {
using F = FormatField;

// 1 -> 2: format 2 adds the 2.5D models, the scene and the timeline, and lets a stroke be
// hidden. A version-1 file has none of them. The values are spelt out here, not taken from the
// structs' defaults, so the step means the same forever.
Result<> oneToTwo(Document& d) {
  d.models.clear();
  d.scene.instances.clear();
  d.scene.camera.position = {0, 0, -1000};
  d.scene.camera.orientation = {0, 0, 0};
  d.scene.camera.zoom = 1;
  d.timeline.fps = 24;
  d.timeline.frameCount = 48;
  d.timeline.tracks.clear();
  for (Stroke& s : d.strokes) s.visible = true;
  return {};
}

// 2 -> 3: format 3 adds brushes (per stroke, with airbrush flow), embedded brush tips, point
// groups (of the sketch layer and of each model, posed per instance) and the deformation
// settings. A format-2 file has none: every stroke stays the solid line it was.
void solidLine(Stroke& s) {
  s.style.brush = BrushStyle{};
  s.flow.clear();
}

Result<> twoToThree(Document& d) {
  for (Stroke& s : d.strokes) solidLine(s);
  for (DocumentModel& m : d.models) {
    m.groups.clear();
    for (Extreme& e : m.extremes)
      for (Stroke& c : e.curves) solidLine(c);
  }
  for (Instance& i : d.scene.instances) eraseInstanceValues(i, kGroupPropertyPrefix);
  d.groups.clear();
  d.tips.clear();
  d.deform.cellsX = 8;
  d.deform.cellsY = 8;
  d.deform.segments = 8;
  d.deform.local = true;
  d.deform.reach = 80;
  return {};
}

// 3 -> 4: format 4 adds skeletons (level 2): each model's bones, bindings and order overrides,
// extremes drawn for bound parts, and each instance's bone pose. A format-3 file has none, and
// none is what a document without them holds (a model without a skeleton is not rigged).
Result<> threeToFour(Document&) { return {}; }

// 4 -> 5: format 5 gives the camera an output. A format-4 file was seen on a canvas of whatever
// size the window had, from the paper's top-left: a 1280x720 picture on the paper colour is what
// it showed on such a canvas, framed from the same corner.
Result<> fourToFive(Document& d) {
  d.scene.camera.output.width = 1280;
  d.scene.camera.output.height = 720;
  d.scene.camera.output.background = OutputBackground::Paper;
  d.scene.camera.output.safeArea = true;
  return {};
}

// 5 -> 6: format 6 lets brush tips turn and stretch with the pen's tilt (off in a format-5
// file: no tilt settings, no lean tracks), and the airbrush's flow becomes ticks of time, one
// dab's paint between each tick and the next (Stroke::flow). A format-5 flow was n dabs at each
// place where the pen rested: the first place becomes n + 1 equal ticks and every later one n,
// so the total paint stays exactly the same and all but one dab per later place stays where it
// was (that one is spread over the way from the previous place).
std::vector<float> ticksOfRestingFlow(const std::vector<float>& dabs) {
  std::vector<float> ticks;
  if (dabs.empty()) return ticks;
  ticks.reserve(dabs.size() + 1);
  ticks.push_back(dabs.front());
  ticks.insert(ticks.end(), dabs.begin(), dabs.end());
  return ticks;
}

void untilted(Stroke& s) {
  s.style.brush.tiltTurns = false;
  s.style.brush.tiltStretch = 0;
  s.lean.clear();
  s.flow = ticksOfRestingFlow(s.flow);
}

Result<> fiveToSix(Document& d) {
  for (Stroke& s : d.strokes) untilted(s);
  for (DocumentModel& m : d.models)
    for (Extreme& e : m.extremes)
      for (Stroke& c : e.curves) untilted(c);
  return {};
}
// 7 -> 8: format 8 adds trees (chapter 8): a model may be a tree (its rules and look) or an
// element of the tree repository. A format-7 file has neither, and a model that is no tree and
// has no role is what a document without them holds: nothing to convert.
Result<> sevenToEight(Document&) { return {}; }
// 8 -> 9: format 9 adds facial emotion channels (a channel's parts), emotion groups and the
// generator's mark on an extreme (chapter 6). A format-8 file has none: every channel is the
// whole model's, no extreme was generated, and there is no group to fill.
Result<> eightToNine(Document&) { return {}; }
// 9 -> 10: format 10 adds gaseous phenomena (chapter 9): a model may be a phenomenon (its
// extremes its animation path, its "gas" the emission, components and physics). A format-9
// file has none, and a model without "gas" is an ordinary model: nothing to convert.
Result<> nineToTen(Document&) { return {}; }
// 10 -> 11: format 11 adds approximate 3D models (chapter 5): a model's "approx" holds its
// objects, their pose per extreme, the paint on them and the silhouette curves copied from them.
// A format-10 file has none, and a model without "approx" has no objects: nothing to convert.
Result<> tenToEleven(Document&) { return {}; }
}  // namespace

FieldSet Migrations::unknownIn(int version) const {
  FieldSet out;
  for (const MigrationStep& step : steps)
    if (step.from >= version) out |= step.added;
  return out;
}

const Migrations& projectMigrations() {
  static const Migrations table{
      1,
      {{1, "models, scene and timeline added; strokes may be hidden",
        {F::Models, F::Scene, F::Timeline, F::StrokeVisible}, oneToTwo},
       {2, "brushes, brush tips, point groups and deformation settings added",
        {F::Groups, F::Deform, F::Tips, F::StrokeFlow, F::StyleBrush, F::ModelGroups, F::InstanceGroupAngles},
        twoToThree},
       {3, "skeletons, extremes drawn for bound parts and bone poses added",
        {F::ModelSkeleton, F::ExtremePartCoords, F::InstanceBonePoses}, threeToFour},
       {4, "the camera's output (size, background, safe area) added", {F::CameraOutput}, fourToFive},
       {5, "brush tips turn and stretch with the pen's tilt; airbrush flow in ticks of time",
        {F::BrushTilt, F::StrokeLean}, fiveToSix},
       {6, "point groups get joint limits; drawn arcs of motion added",
        {F::GroupLimits, F::MotionPaths}, sixToSeven},
       {7, "trees added: tree models and the tree repository", {F::ModelTree, F::ModelTreeRole}, sevenToEight},
       {8, "facial emotion channels, emotion groups and generated expressions added",
        {F::ChannelParts, F::ExtremeGenerated, F::ModelEmotionGroups}, eightToNine},
       {9, "gaseous phenomena added", {F::ModelGas}, nineToTen},
       {10, "approximate 3D models added", {F::ModelApprox}, tenToEleven}}};
  return table;
}

Result<> migrate(Document& doc, int fromVersion, const Migrations& table) {
  if (fromVersion < table.oldest || fromVersion > table.current())
    return refuse("no migration from format " + std::to_string(fromVersion) + " (this Inkbetween reads " +
                  std::to_string(table.oldest) + " to " + std::to_string(table.current()) + ")");
  for (int v = fromVersion; v < table.current(); ++v) {
    const MigrationStep& step = table.steps[std::size_t(v - table.oldest)];
    if (step.from != v)
      return refuse("migration table is out of order: step " + std::to_string(v - table.oldest) +
                    " reads format " + std::to_string(step.from) + ", not " + std::to_string(v));
    if (Result<> r = step.fill(doc); !r)
      return refuse("migrating format " + std::to_string(v) + " to " + std::to_string(v + 1) + " (" + step.what +
                    "): " + r.error());
  }
  return {};
}

}  // namespace ink::io
