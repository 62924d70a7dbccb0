// App: the scene and timeline calls of the page (instances, camera, keys, frame rate and
// length, the current frame) and the animation frame the camera view shows.
#include <cmath>

#include "core/anim/onion_skin.hpp"
#include "wasm/app.hpp"

namespace ink {
namespace {

bool readInstanceProperty(const Instance& in, const std::string& p, double& v) {
  if (p == "position.x") v = in.position.x;
  else if (p == "position.y") v = in.position.y;
  else if (p == "position.z") v = in.position.z;
  else if (p == "yaw") v = in.orientation.yaw;
  else if (p == "pitch") v = in.orientation.pitch;
  else if (p == "roll") v = in.orientation.roll;
  else return false;
  return true;
}

bool writeTransform(glm::dvec3& pos, Orientation& o, const std::string& p, double v) {
  if (p == "position.x") pos.x = v;
  else if (p == "position.y") pos.y = v;
  else if (p == "position.z") pos.z = v;
  else if (p == "yaw") o.yaw = v;
  else if (p == "pitch") o.pitch = v;
  else if (p == "roll") o.roll = v;
  else return false;
  return true;
}

const Instance* findInstance(const Scene& s, const std::string& id) {
  for (const Instance& i : s.instances) {
    if (i.id == id) return &i;
  }
  return nullptr;
}

}  // namespace

std::string App::addInstance(const std::string& modelId) {
  EditResult r = editor_.addInstance(modelId, glm::dvec3(0, 0, 0), Orientation{});
  return done(r) ? r.id : std::string();
}

bool App::deleteInstance(const std::string& instanceId) { return done(editor_.removeInstance(instanceId)); }

bool App::setProperty(const std::string& object, const std::string& property, double value) {
  if (!std::isfinite(value)) { lastError_ = "not a number"; return false; }
  const Scene& scene = editor_.document().scene;
  if (object == "camera") {
    Camera c = scene.camera;
    if (property == "zoom") {
      if (!(value > 0)) { lastError_ = "zoom must be positive"; return false; }
      c.zoom = value;
    } else if (!writeTransform(c.position, c.orientation, property, value)) {
      lastError_ = "the camera has no property " + property;
      return false;
    }
    return done(editor_.setCamera(c));
  }
  const Instance* in = findInstance(scene, object);
  if (!in) { lastError_ = "no instance " + object; return false; }
  if (property.rfind("channel:", 0) == 0) {
    Key k;
    k.frame = frame_;
    k.value = value;
    return setKey(object, property, frame_, k);
  }
  glm::dvec3 pos = in->position;
  Orientation o = in->orientation;
  if (!writeTransform(pos, o, property, value)) { lastError_ = "an instance has no property " + property; return false; }
  return done(editor_.placeInstance(object, pos, o));
}

double App::propertyValue(const std::string& object, const std::string& property) const {
  const Document& doc = editor_.document();
  if (const Track* t = doc.timeline.find(TrackTarget{object, property}); t && t->animates()) return t->valueAt(frame_);
  double v = 0;
  if (object == "camera") {
    const Camera& c = doc.scene.camera;
    if (property == "zoom") return c.zoom;
    Instance as{};
    as.position = c.position;
    as.orientation = c.orientation;
    return readInstanceProperty(as, property, v) ? v : 0;
  }
  const Instance* in = findInstance(doc.scene, object);
  if (!in) return 0;
  if (readInstanceProperty(*in, property, v)) return v;
  if (property.rfind("channel:", 0) == 0) {
    std::string channel = property.substr(8);
    for (const auto& [id, value] : in->channelValues) {
      if (id == channel) return value;
    }
    if (const Model* m = model(in->modelId)) {
      if (auto i = m->channelIndex(channel)) return m->channels[*i].defaultValue;
    }
  }
  return 0;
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
    std::vector<Stroke> d = evaluator_.evaluate(doc.scene, doc.timeline, f).drawing;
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
