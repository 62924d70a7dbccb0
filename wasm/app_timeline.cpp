// App: the scene and timeline calls of the page (instances, camera, keys, frame rate and
// length, the current frame) and the animation frame the camera view shows.
#include <cmath>

#include "core/anim/onion_skin.hpp"
#include "core/anim/track_property.hpp"
#include "core/doc/keyable.hpp"
#include "wasm/app.hpp"

namespace ink {
namespace {

const Instance* findInstance(const Scene& s, const std::string& id) {
  for (const Instance& i : s.instances) {
    if (i.id == id) return &i;
  }
  return nullptr;
}

}  // namespace

std::string App::addInstance(const std::string& modelId) {
  auto r = editor_.addInstance(modelId, glm::dvec3(0, 0, 0), Orientation{});
  return done(r) ? r.value() : std::string();
}

bool App::deleteInstance(const std::string& instanceId) { return done(editor_.removeInstance(instanceId)); }

bool App::setProperty(const std::string& object, const std::string& property, double value) {
  if (!std::isfinite(value)) { lastError_ = "not a number"; return false; }
  const std::optional<Keyable> k = parseKeyable(property);
  if (!k) { lastError_ = "unknown property " + property; return false; }
  const Scene& scene = editor_.document().scene;
  if (object == "camera") {
    if (k->level == Keyable::Level::Scene && k->scene.kind == PropertyKind::Zoom && !(value > 0)) {
      lastError_ = "zoom must be positive";
      return false;
    }
    Camera c = scene.camera;
    if (k->level != Keyable::Level::Scene || !writeProperty(c, k->scene, value)) {
      lastError_ = "the camera has no property " + property;
      return false;
    }
    return done(editor_.setCamera(c));
  }
  const Instance* in = findInstance(scene, object);
  if (!in) { lastError_ = "no instance " + object; return false; }
  if (k->level == Keyable::Level::Scene && !instanceHas(k->scene)) {
    lastError_ = "an instance has no property " + property;
    return false;
  }
  // A channel value or group angle is only ever set through a key; the placement is the
  // instance's own.
  if (k->level == Keyable::Level::Group || (k->level == Keyable::Level::Scene && k->scene.kind == PropertyKind::Channel)) {
    Key key;
    key.frame = frame_;
    key.value = value;
    return setKey(object, property, frame_, key);
  }
  Instance placed = *in;
  if (k->level == Keyable::Level::Scene) writeProperty(placed, k->scene, value);  // a bone's turn is keyed by posing
  return done(editor_.placeInstance(object, placed.position, placed.orientation));
}

double App::propertyValue(const std::string& object, const std::string& property) const {
  const Document& doc = editor_.document();
  if (const Track* t = doc.timeline.find(TrackTarget{object, property}); t && t->animates()) return t->valueAt(frame_);
  if (object == "camera") {
    const std::optional<TrackProperty> p = parseTrackProperty(property);
    return p ? readProperty(doc.scene.camera, *p).value_or(0) : 0;
  }
  const Instance* in = findInstance(doc.scene, object);
  if (!in) return 0;
  return readInstanceProperty(*in, property, model(in->modelId)).value_or(0);
}

bool App::setKey(const std::string& object, const std::string& property, double frame, Key key) {
  key.frame = frame;
  return done(editor_.setKey(TrackTarget{object, property}, key));
}

bool App::deleteKey(const std::string& object, const std::string& property, double frame) {
  return done(editor_.deleteKey(TrackTarget{object, property}, frame));
}

bool App::moveKey(const std::string& object, const std::string& property, double from, double to) {
  return done(editor_.moveKey(TrackTarget{object, property}, from, to));
}

bool App::setFps(int fps) { return done(editor_.setFps(fps)); }
bool App::setFrameCount(int frames) {
  bool ok = done(editor_.setFrameCount(frames));
  if (ok) goToFrame(frame_);
  return ok;
}

void App::goToFrame(double frame) {
  if (!std::isfinite(frame)) return;
  double last = std::max(0, editor_.document().timeline.frameCount - 1);
  frame_ = std::fmin(last, std::fmax(0.0, frame));
}

void App::setCameraView(bool on) { cameraView_ = on; }

void App::setOnion(int before, int after, double opacity) {
  onionBefore_ = std::max(0, std::min(10, before));
  onionAfter_ = std::max(0, std::min(10, after));
  onionOpacity_ = std::isfinite(opacity) ? std::fmin(1.0, std::fmax(0.0, opacity)) : 0.35;
}

void App::showAnimation() {
  const Document& doc = editor_.document();
  // One cache build per edit, not one per onion frame.
  if (!evaluatorReady_ || evaluatorRevision_ != editor_.documentRevision()) {
    evaluator_.setModels(doc.models);
    evaluatorRevision_ = editor_.documentRevision();
    evaluatorReady_ = true;
  }
  scratch_.strokes.clear();
  const double last = std::max(0, doc.timeline.frameCount - 1);
  OnionSkin skin;
  skin.opacity = float(onionOpacity_);
  for (double f : onionFrames(frame_, onionBefore_, onionAfter_)) {
    if (f > last) continue;
    const bool before = f < frame_;
    const int distance = int(std::lround(std::abs(f - frame_)));
    // Aside: an onion frame must not become the previous frame of the one on show.
    std::vector<Stroke> d = evaluator_.evaluateAside(doc.scene, doc.timeline, f).drawing;
    tintDrawing(d, before ? skin.beforeTint : skin.afterTint, skin.tintAmount,
                onionOpacity(skin, distance, before ? onionBefore_ : onionAfter_));
    const std::string prefix = "onion" + std::to_string(before ? -distance : distance) + ":";
    for (Stroke& s : d) {
      s.id = prefix + s.id;
      scratch_.strokes.push_back(std::move(s));
    }
  }
  const EvaluatedFrame& now = evaluator_.evaluate(doc.scene, doc.timeline, frame_);
  scratch_.strokes.insert(scratch_.strokes.end(), now.drawing.begin(), now.drawing.end());
}

}  // namespace ink
