#include "core/studio/snapshot.hpp"

#include "core/anim/track_property.hpp"
#include "core/doc/keyable.hpp"
#include "core/group/group_property.hpp"
#include "core/rig/bone_property.hpp"
#include "core/studio/studio.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {
namespace {

ToolsState toolsOf(const Studio& s) {
  ToolsState x;
  x.tool = std::string(toName(s.tool()));
  x.shown = std::string(toName(s.shown()));
  x.canDraw = s.canDraw();
  x.posing = s.posing();
  x.canUndo = s.canUndo();
  x.canRedo = s.canRedo();
  x.undoLabel = s.undoLabel();
  x.redoLabel = s.redoLabel();
  x.selectionCount = int(s.selectionCount());
  x.colourEverywhere = s.selectionOneColourEverywhere();
  x.view = s.view();
  x.pickShape = std::string(toName(s.pickShape()));
  x.pickedPointCount = int(s.pickedPointCount());
  x.pointPivot = {s.pointPivot().x, s.pointPivot().y};
  x.restoredGroup = s.restoredGroup();
  x.toolMessage = s.toolMessage();
  x.note = s.note();
  x.noteCount = s.noteCount();
  x.deformSourceReady = s.deformSourceReady();
  x.selectedBone = s.selectedBone();
  x.showWeights = s.showWeights();
  x.ikChainLength = int(s.ikChainLength());
  x.groupChainLength = int(s.groupChainLength());
  x.brush = s.brushStyle();
  x.renderQuality = s.renderQuality();
  return x;
}

SelectionState selectionOf(const Studio& s) {
  return {s.selectedModel(), s.currentPart(), s.sliders(), s.timelineInstance(), s.poseInstance()};
}

PlayheadState playheadOf(const Studio& s) {
  return {s.currentFrame(), s.playing(), s.looping(), s.cameraView(), s.onion()};
}

std::vector<ModelInfo> modelsOf(const Document& doc) {
  std::vector<ModelInfo> out;
  out.reserve(doc.models.size());
  for (const DocumentModel& m : doc.models) out.push_back(infoOf(m));
  return out;
}

void addValues(const Studio& s, const std::string& object, const std::vector<std::string>& properties,
               std::vector<PropertyValue>& out) {
  for (const std::string& p : properties) {
    Result<double> v = s.propertyValue(object, p);
    if (v) out.push_back({object, p, v.value()});
  }
}

FrameState frameOf(const Studio& s) {
  const Document& doc = s.document();
  FrameState x;
  x.frame = s.currentFrame();
  x.instance = s.timelineInstance();
  if (const Instance* in = findInstance(doc.scene, x.instance)) {
    if (const DocumentModel* m = findModel(doc, in->modelId)) {
      std::vector<std::string> properties;
      // Bone angles come whole, as poses: the timeline shows one row per bone.
      for (std::string& p : instanceKeyableProperties(*m))
        if (p.rfind(kBonePropertyPrefix, 0) != 0) properties.push_back(std::move(p));
      addValues(s, x.instance, properties, x.values);
      x.bonePoses = s.copyPose(x.instance);
    }
  }
  addValues(s, "camera", cameraKeyableProperties(), x.values);
  x.hierarchyInstance = s.hierarchyInstance(s.selectedModel());
  if (const DocumentModel* m = findModel(doc, s.selectedModel()); m && !x.hierarchyInstance.empty()) {
    std::vector<std::string> angles;
    for (const PointGroup& g : m->groups) angles.push_back(kGroupPropertyPrefix + g.id);
    addValues(s, x.hierarchyInstance, angles, x.hierarchy);
  }
  return x;
}

}  // namespace

namespace {

/// Replaces the part by `now` if it differs; whether it did.
template <class T>
bool keep(Stamped<T>& part, T now, bool built, std::uint64_t next) {
  if (built && now == part.value) return false;
  part.value = std::move(now);
  part.stamp = next;
  return true;
}

}  // namespace

void SnapshotBuilder::update(Studio& s, SnapshotCache& c) {
  StudioSnapshot& snap = c.snapshot;
  const std::uint64_t documentRevision = s.documentRevision();
  const std::uint64_t next = snap.revision + 1;
  bool changed = false;
  const bool documentMoved = !c.built || c.documentRevision != documentRevision;
  if (documentMoved || c.touched != s.touched_) {
    changed |= keep(snap.tools, toolsOf(s), c.built, next);
    changed |= keep(snap.selection, selectionOf(s), c.built, next);
    changed |= keep(snap.playhead, playheadOf(s), c.built, next);
  }
  // A drag previews on the document, moving its revision every frame: the part is kept when
  // what it shows is the same.
  if (documentMoved || !(c.target == s.editor_.target()) || c.inbetweenStamp != s.editor_.inbetweenStamp()) {
    const Document& doc = s.document();
    DocumentParts& d = snap.document;
    changed |= keep(d.models, modelsOf(doc), c.built, next);
    changed |= keep(d.sortingOrder, s.sortingOrder(), c.built, next);
    changed |= keep(d.scene, SceneState{doc.name, infoOf(doc.scene), infoOf(doc.timeline)}, c.built, next);
    changed |= keep(d.tips, s.brushTips(), c.built, next);
    changed |= keep(d.groups, GroupsState{s.groups(), s.deformSettings()}, c.built, next);
  }
  const std::string timelineInstance = s.timelineInstance();
  if (documentMoved || c.frame != s.currentFrame() || c.timelineInstance != timelineInstance ||
      c.selectedModel != s.selectedModel())
    changed |= keep(snap.atFrame, frameOf(s), c.built, next);
  c.built = true;
  c.touched = s.touched_;
  c.documentRevision = documentRevision;
  c.target = s.editor_.target();
  c.inbetweenStamp = s.editor_.inbetweenStamp();
  c.frame = s.currentFrame();
  c.timelineInstance = timelineInstance;
  c.selectedModel = s.selectedModel();
  if (changed) snap.revision = next;
}

std::uint64_t Studio::snapshotRevision() {
  SnapshotBuilder::update(*this, snapshot_);
  return snapshot_.snapshot.revision;
}

const StudioSnapshot& Studio::snapshot() {
  SnapshotBuilder::update(*this, snapshot_);
  return snapshot_.snapshot;
}

}  // namespace ink
