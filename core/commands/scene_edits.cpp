#include "core/commands/scene_edits.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "core/base/number_text.hpp"
#include "core/doc/keyable.hpp"
#include "core/doc/tree_keyable.hpp"

namespace ink {

namespace {

constexpr double kSameFrame = 1e-9;

bool finite3(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finiteO(const Orientation& o) {
  return std::isfinite(o.yaw) && std::isfinite(o.pitch) && std::isfinite(o.roll);
}

const Instance* instanceOf(const Scene& s, const std::string& id) {
  for (const Instance& in : s.instances)
    if (in.id == id) return &in;
  return nullptr;
}

PlannedEdit sceneEdit(const Document& doc, Scene after, const char* label, std::string id = {}) {
  PlannedEdit p;
  p.id = std::move(id);
  p.edit = modelEdit(doc, {}, label);
  p.edit.sceneBefore = doc.scene;
  p.edit.sceneAfter = std::move(after);
  return p;
}

/// Why `t` can't be animated ("" when it can).
std::string checkTarget(const Document& doc, const TrackTarget& t) {
  const std::optional<Keyable> k = parseKeyable(t.property);
  if (t.object == "camera") {
    if (k && k->level == Keyable::Level::Scene && cameraHas(k->scene)) return {};
    return "the camera has no " + t.property;
  }
  const Instance* in = instanceOf(doc.scene, t.object);
  if (!in) return "no instance " + t.object;
  if (!k || (k->level == Keyable::Level::Scene && !instanceHas(k->scene))) return "unknown property " + t.property;
  if (k->level == Keyable::Level::Scene && k->scene.kind != PropertyKind::Channel) return {};
  auto m = modelIndex(doc.models, in->modelId);
  if (!m) return "instance " + t.object + " has no model";
  const DocumentModel& model = doc.models[*m];
  switch (k->level) {
    case Keyable::Level::Scene: {
      auto c = model.channelIndex(k->scene.channel);
      if (!c || model.channels[*c].kind != ChannelKind::Custom) return "no custom channel " + k->scene.channel;
      return {};
    }
    case Keyable::Level::Group:
      for (const PointGroup& g : model.groups)
        if (g.id == k->id) return {};
      return "no group " + k->id + " in model " + model.id;
    case Keyable::Level::Bone:
      if (model.skeleton.boneIndex(k->id) == kNoBone) return "no bone " + k->id + " in model " + model.id;
      return {};
    case Keyable::Level::Tree:
      if (!model.tree.isTree) return "model " + model.id + " is not a tree (" + t.property + " keys a tree's look)";
      return {};
  }
  return "unknown property " + t.property;
}

Track* trackOf(Timeline& tl, const TrackTarget& t) {
  for (Track& tr : tl.tracks)
    if (tr.target == t) return &tr;
  return nullptr;
}

std::vector<Key>::iterator keyAt(Track& tr, double frame) {
  return std::find_if(tr.keys.begin(), tr.keys.end(),
                      [&](const Key& k) { return std::abs(k.frame - frame) < kSameFrame; });
}

void insertSorted(Track& tr, Key k) {
  auto at = std::lower_bound(tr.keys.begin(), tr.keys.end(), k.frame,
                             [](const Key& a, double f) { return a.frame < f; });
  tr.keys.insert(at, k);
}

}  // namespace

EditPlan planAddInstance(const Document& doc, const std::string& modelId, glm::dvec3 position, Orientation o) {
  if (!modelIndex(doc.models, modelId)) return refuse("no model " + modelId);
  if (!finite3(position) || !finiteO(o)) return refuse("position and orientation must be numbers");
  Document ids;
  ids.nextId = doc.nextId;
  Scene after = doc.scene;
  Instance in;
  in.id = ids.newId('i');
  in.modelId = modelId;
  in.position = position;
  in.orientation = o;
  std::string id = in.id;
  after.instances.push_back(std::move(in));
  PlannedEdit p = sceneEdit(doc, std::move(after), "Add instance", id);
  p.edit.nextIdAfter = ids.nextId;
  return p;
}

EditPlan planPlaceInstance(const Document& doc, const std::string& instanceId, glm::dvec3 position, Orientation o) {
  if (!instanceOf(doc.scene, instanceId)) return refuse("no instance " + instanceId);
  if (!finite3(position) || !finiteO(o)) return refuse("position and orientation must be numbers");
  Scene after = doc.scene;
  for (Instance& in : after.instances)
    if (in.id == instanceId) in.position = position, in.orientation = o;
  return sceneEdit(doc, std::move(after), "Place instance");
}

EditPlan planRemoveInstance(const Document& doc, const std::string& instanceId) {
  if (!instanceOf(doc.scene, instanceId)) return refuse("no instance " + instanceId);
  Scene after = doc.scene;
  std::erase_if(after.instances, [&](const Instance& in) { return in.id == instanceId; });
  PlannedEdit p = sceneEdit(doc, std::move(after), "Remove instance");
  Timeline tl = doc.timeline;
  std::erase_if(tl.tracks, [&](const Track& t) { return t.target.object == instanceId; });
  std::erase_if(tl.motionPaths, [&](const MotionPath& m) { return m.instance == instanceId; });
  if (!(tl == doc.timeline)) p.edit.timelineBefore = doc.timeline, p.edit.timelineAfter = std::move(tl);
  return p;
}

EditPlan planSetCamera(const Document& doc, const Camera& camera) {
  if (!finite3(camera.position) || !finiteO(camera.orientation) || !std::isfinite(camera.zoom) || camera.zoom <= 0)
    return refuse("camera needs finite numbers and a positive zoom");
  for (int side : {camera.output.width, camera.output.height})
    if (side < kMinOutputSide || side > kMaxOutputSide) return refuse("the output's sides are 16 to 8192 px");
  Scene after = doc.scene;
  after.camera = camera;
  return sceneEdit(doc, std::move(after), "Camera");
}

EditPlan planSetKey(const Document& doc, const TrackTarget& target, Key key) {
  if (std::string err = checkTarget(doc, target); !err.empty()) return refuse(err);
  if (!std::isfinite(key.frame) || key.frame < 0 || !std::isfinite(key.value))
    return refuse("a key needs a frame >= 0 and a value");
  for (double v : {key.tension, key.continuity, key.bias})
    if (!std::isfinite(v) || v < -1 || v > 1) return refuse("tension, continuity and bias lie in -1..1");
  if (const TreeProperty* p = treeProperty(target.property); p && (key.value < p->lo || key.value > p->hi))
    return refuse(target.property + " is " + frameText(p->lo) + " to " + frameText(p->hi) + ", not " +
                  frameText(key.value));
  Timeline tl = doc.timeline;
  Track* tr = trackOf(tl, target);
  if (!tr) tl.tracks.push_back({target, {}}), tr = &tl.tracks.back();
  if (auto k = keyAt(*tr, key.frame); k != tr->keys.end()) *k = key;
  else insertSorted(*tr, key);
  return planTimeline(doc, std::move(tl), "Key");
}

EditPlan planDeleteKey(const Document& doc, const TrackTarget& target, double frame) {
  Timeline tl = doc.timeline;
  Track* tr = trackOf(tl, target);
  if (!tr) return refuse("no track " + target.object + " " + target.property);
  auto k = keyAt(*tr, frame);
  if (k == tr->keys.end()) return refuse("no key at frame " + frameText(frame));
  tr->keys.erase(k);
  if (tr->keys.empty()) std::erase_if(tl.tracks, [&](const Track& t) { return t.target == target; });
  return planTimeline(doc, std::move(tl), "Delete key");
}

EditPlan planMoveKey(const Document& doc, const TrackTarget& target, double from, double to) {
  if (!std::isfinite(to) || to < 0) return refuse("a key needs a frame >= 0");
  Timeline tl = doc.timeline;
  Track* tr = trackOf(tl, target);
  if (!tr) return refuse("no track " + target.object + " " + target.property);
  auto k = keyAt(*tr, from);
  if (k == tr->keys.end()) return refuse("no key at frame " + frameText(from));
  if (std::abs(from - to) < kSameFrame) return planTimeline(doc, std::move(tl), "Move key");
  if (keyAt(*tr, to) != tr->keys.end()) return refuse("a key already sits at frame " + frameText(to));
  Key moved = *k;
  moved.frame = to;
  tr->keys.erase(k);
  insertSorted(*tr, moved);
  return planTimeline(doc, std::move(tl), "Move key");
}

EditPlan planSetFps(const Document& doc, int fps) {
  if (!isFrameRate(fps)) return refuse("the frame rate is " + frameRateChoices() + " frames per second");
  Timeline tl = doc.timeline;
  tl.fps = fps;
  return planTimeline(doc, std::move(tl), "Frame rate");
}

EditPlan planSetFrameCount(const Document& doc, int frames) {
  if (frames < 1 || frames > kMaxFrameCount)
    return refuse("the length is a whole number of frames, 1 to " + std::to_string(kMaxFrameCount));
  Timeline tl = doc.timeline;
  tl.frameCount = frames;
  return planTimeline(doc, std::move(tl), "Length");
}

EditPlan planTimeline(const Document& doc, Timeline after, const char* label) {
  PlannedEdit p;
  p.edit = modelEdit(doc, {}, label);
  p.edit.timelineBefore = doc.timeline;
  p.edit.timelineAfter = std::move(after);
  return p;
}

std::string frameText(double frame) { return numberText(frame); }

}  // namespace ink
