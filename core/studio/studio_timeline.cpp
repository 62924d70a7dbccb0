// The studio's scene and timeline calls: instances, properties and keys, frame rate and length,
// the playhead, playback and onion skins.
#include <cmath>
#include <optional>

#include "core/anim/track_property.hpp"
#include "core/doc/keyable.hpp"
#include "core/studio/studio.hpp"
#include "core/studio/studio_checks.hpp"
#include "core/studio/studio_names.hpp"

namespace ink {
namespace {

/// The key frame before (direction < 0) or after `frame` on any track, if any.
std::optional<double> neighbourKey(const Timeline& timeline, double frame, int direction) {
  std::optional<double> best;
  for (const Track& t : timeline.tracks) {
    for (const Key& k : t.keys) {
      const bool side = direction < 0 ? k.frame < frame : k.frame > frame;
      if (side && (!best || (direction < 0 ? k.frame > *best : k.frame < *best))) best = k.frame;
    }
  }
  return best;
}

}  // namespace

Result<std::string> Studio::addInstance(const std::string& modelId) {
  std::string id = modelId;
  if (id.empty()) id = !selected_.empty() ? selected_ : document().models.empty() ? "" : document().models[0].id;
  if (id.empty()) return refuse("make a model first (Models → New)");
  Result<std::string> r = done(editor_.addInstance(id, glm::dvec3(0, 0, 0), Orientation{}));
  if (r) setTimelineInstance(r.value());
  return r;
}

Result<> Studio::deleteInstance(const std::string& instanceId) { return done(editor_.removeInstance(instanceId)); }

Result<> Studio::setTimelineInstance(const std::string& instanceId) {
  if (!instanceId.empty() && !findInstance(document().scene, instanceId)) return refuse("no instance " + instanceId);
  timelineInstance_ = instanceId;
  // The Pose tool poses the instance the timeline shows.
  poseInstance_.clear();
  touch();
  return {};
}

std::string Studio::timelineInstance() const {
  const Scene& scene = document().scene;
  if (!timelineInstance_.empty() && findInstance(scene, timelineInstance_)) return timelineInstance_;
  return scene.instances.empty() ? std::string() : scene.instances[0].id;
}

Result<> Studio::setProperty(const std::string& object, const std::string& property, double value) {
  if (!std::isfinite(value)) return refuse("a property's value must be a number");
  const std::optional<Keyable> k = parseKeyable(property);
  if (!k) return refuse("unknown property " + property);
  const bool scene = k->level == Keyable::Level::Scene;
  if (object == "camera") {
    if (scene && k->scene.kind == PropertyKind::Zoom && !(value > 0)) return refuse("zoom must be positive");
    Camera c = document().scene.camera;
    if (!scene || !writeProperty(c, k->scene, value)) return refuse("the camera has no property " + property);
    return done(editor_.setCamera(c));
  }
  const Instance* in = findInstance(document().scene, object);
  if (!in) return refuse("no instance " + object);
  if (scene && !instanceHas(k->scene)) return refuse("an instance has no property " + property);
  // A channel value, a group angle or a bone's turn is only ever set through a key; the
  // placement is the instance's own.
  if (!scene || k->scene.kind == PropertyKind::Channel)
    return setKey(object, property, currentFrame(), value, "linear", 0, 0, 0);
  Instance placed = *in;
  writeProperty(placed, k->scene, value);
  return done(editor_.placeInstance(object, placed.position, placed.orientation));
}

Result<> Studio::setValue(const std::string& object, const std::string& property, double value, bool key) {
  const Track* t = document().timeline.find(TrackTarget{object, property});
  if (key || (t && t->animates())) return setKey(object, property, currentFrame(), value, "linear", 0, 0, 0);
  return setProperty(object, property, value);
}

Result<double> Studio::propertyValue(const std::string& object, const std::string& property) const {
  const Document& doc = document();
  const std::optional<Keyable> k = parseKeyable(property);
  if (!k) return refuse("unknown property " + property);
  // On a drawn path the position is the path's (the keys land on it): what the paper shows.
  if ((property == "position.x" || property == "position.y") && hasMotionPath(object))
    if (Result<Vec2> at = instancePositionAt(object, currentFrame()))
      return property == "position.x" ? at.value().x : at.value().y;
  if (const Track* t = doc.timeline.find(TrackTarget{object, property}); t && t->animates())
    return t->valueAt(currentFrame());
  if (object == "camera") {
    std::optional<double> v = k->level == Keyable::Level::Scene ? readProperty(doc.scene.camera, k->scene) : std::nullopt;
    if (!v) return refuse("the camera has no property " + property);
    return *v;
  }
  const Instance* in = findInstance(doc.scene, object);
  if (!in) return refuse("no instance " + object);
  std::optional<double> v = readInstanceProperty(*in, property, model(in->modelId));
  if (!v) return refuse("an instance has no property " + property);
  return *v;
}

Result<> Studio::setKey(const std::string& object, const std::string& property, double frame, double value,
                        std::string_view interpolation, double tension, double continuity, double bias) {
  Result<KeyInterpolation> kind = keyInterpolationNamed(interpolation);
  if (!kind) return kind.refusal();
  Key k;
  k.frame = frame;
  k.value = value;
  k.interpolation = kind.value();
  k.tension = tension;
  k.continuity = continuity;
  k.bias = bias;
  return done(editor_.setKey(TrackTarget{object, property}, k));
}

Result<> Studio::deleteKey(const std::string& object, const std::string& property, double frame) {
  return done(editor_.deleteKey(TrackTarget{object, property}, frame));
}

Result<> Studio::moveKey(const std::string& object, const std::string& property, double from, double to) {
  return done(editor_.moveKey(TrackTarget{object, property}, from, to));
}

Result<> Studio::setFps(double fps) {
  if (!wholeNumber(fps)) return refuse("the frame rate is " + frameRateChoices() + " frames per second");
  return done(editor_.setFps(int(fps)));
}

Result<> Studio::setFrameCount(double frames) {
  if (!wholeNumber(frames))
    return refuse("the length is a whole number of frames, 1 to " + std::to_string(kMaxFrameCount));
  Result<> r = done(editor_.setFrameCount(int(frames)));
  if (r) playhead_.fit(document().timeline);
  return r;
}

double Studio::goToFrame(double frame) {
  playhead_.goTo(frame, document().timeline);
  touch();
  return playhead_.frame();
}

double Studio::goToKey(int direction) {
  pause();
  if (std::optional<double> f = neighbourKey(document().timeline, currentFrame(), direction)) goToFrame(*f);
  return currentFrame();
}

void Studio::setCameraView(bool on) {
  playhead_.setCameraView(on);
  touch();
}

void Studio::setOnion(double before, double after, double opacity) {
  auto count = [](double v) { return std::isfinite(v) ? int(std::lround(std::fmin(1e6, std::fmax(-1e6, v)))) : 0; };
  playhead_.setOnion(count(before), count(after), opacity);
  touch();
}

void Studio::play(double nowMs) {
  playhead_.play(nowMs, document().timeline);
  touch();
}

void Studio::pause() {
  playhead_.pause();
  touch();
}

void Studio::setLoop(bool on) {
  playhead_.setLoop(on);
  touch();
}

bool Studio::tick(double nowMs) {
  const bool wasPlaying = playhead_.playing();
  if (playhead_.tick(nowMs, document().timeline) || wasPlaying != playhead_.playing()) touch();
  return playhead_.playing();
}

}  // namespace ink
