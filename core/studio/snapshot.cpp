#include "core/studio/snapshot.hpp"

#include "core/anim/track_property.hpp"
#include "core/studio/studio.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {
namespace {

SessionState sessionOf(const Studio& s) {
  SessionState x;
  x.tool = std::string(toName(s.tool()));
  x.shown = std::string(toName(s.shown()));
  x.canDraw = s.canDraw();
  x.posing = s.posing();
  x.cameraView = s.cameraView();
  x.playing = s.playing();
  x.loop = s.looping();
  x.frame = s.currentFrame();
  x.onion = s.onion();
  x.canUndo = s.canUndo();
  x.canRedo = s.canRedo();
  x.undoLabel = s.undoLabel();
  x.redoLabel = s.redoLabel();
  x.selectionCount = int(s.selectionCount());
  x.view = s.view();
  x.selectedModel = s.selectedModel();
  x.currentPart = s.currentPart();
  x.sliders = s.sliders();
  x.pickShape = std::string(toName(s.pickShape()));
  x.pickedPointCount = int(s.pickedPointCount());
  x.pointPivot = {s.pointPivot().x, s.pointPivot().y};
  x.restoredGroup = s.restoredGroup();
  x.toolMessage = s.toolMessage();
  x.deformSourceReady = s.deformSourceReady();
  x.selectedBone = s.selectedBone();
  x.showWeights = s.showWeights();
  x.ikChainLength = int(s.ikChainLength());
  x.poseInstance = s.poseInstance();
  x.timelineInstance = s.timelineInstance();
  x.brush = s.brushStyle();
  x.renderQuality = s.renderQuality();
  return x;
}

DocumentState documentOf(const Studio& s) {
  const Document& doc = s.document();
  DocumentState x;
  x.name = doc.name;
  for (const Model& m : doc.models) x.models.push_back(infoOf(m));
  x.sortingOrder = s.sortingOrder();
  x.scene = infoOf(doc.scene);
  x.timeline = infoOf(doc.timeline);
  x.tips = s.brushTips();
  x.groups = s.groups();
  x.deform = s.deformSettings();
  return x;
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
    if (const Model* m = findModel(doc, in->modelId)) {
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
  if (const Model* m = findModel(doc, s.selectedModel()); m && !x.hierarchyInstance.empty()) {
    std::vector<std::string> angles;
    for (const PointGroup& g : m->groups) angles.push_back(kGroupPropertyPrefix + g.id);
    addValues(s, x.hierarchyInstance, angles, x.hierarchy);
  }
  return x;
}

}  // namespace

void SnapshotBuilder::update(Studio& s, SnapshotCache& c) {
  StudioSnapshot& snap = c.snapshot;
  const std::uint64_t documentRevision = s.documentRevision();
  const std::uint64_t next = snap.revision + 1;
  bool changed = false;
  const bool documentMoved = !c.built || c.documentRevision != documentRevision;
  if (documentMoved || c.touched != s.touched_) {
    SessionState now = sessionOf(s);
    if (!c.built || !(now == snap.session)) {
      snap.session = std::move(now);
      snap.sessionStamp = next;
      changed = true;
    }
  }
  if (documentMoved || !(c.target == s.editor_.target())) {
    snap.document = documentOf(s);
    snap.documentStamp = next;
    changed = true;
  }
  const std::string timelineInstance = s.timelineInstance();
  if (documentMoved || c.frame != s.currentFrame() || c.timelineInstance != timelineInstance ||
      c.selectedModel != s.selectedModel()) {
    FrameState now = frameOf(s);
    if (!c.built || !(now == snap.atFrame)) {
      snap.atFrame = std::move(now);
      snap.frameStamp = next;
      changed = true;
    }
  }
  c.built = true;
  c.touched = s.touched_;
  c.documentRevision = documentRevision;
  c.target = s.editor_.target();
  c.frame = s.currentFrame();
  c.timelineInstance = timelineInstance;
  c.selectedModel = s.selectedModel();
  if (changed) snap.revision = next;
}

std::uint64_t Studio::revision() {
  SnapshotBuilder::update(*this, snapshot_);
  return snapshot_.snapshot.revision;
}

const StudioSnapshot& Studio::snapshot() {
  SnapshotBuilder::update(*this, snapshot_);
  return snapshot_.snapshot;
}

}  // namespace ink
