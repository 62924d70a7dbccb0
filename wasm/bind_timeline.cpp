// The scene and the timeline: instances, properties and keys, the playhead, playback, onion skins.
#include "wasm/bind.hpp"

namespace ink {

using emscripten::val;
using js::toJs;

void bindTimeline(StudioClass& c) {
  c.function("sceneInfo", +[](const Page& p) { return toJs(p.studio.scene()); })
      .function("timelineInfo", +[](const Page& p) { return toJs(p.studio.timeline()); })
      .function("addInstance", +[](Page& p, std::string model) { return toJs(p.studio.addInstance(model)); })
      .function("deleteInstance", +[](Page& p, std::string id) { return toJs(p.studio.deleteInstance(id)); })
      .function("setTimelineInstance", +[](Page& p, std::string id) { return toJs(p.studio.setTimelineInstance(id)); })
      .function("timelineInstance", +[](const Page& p) { return p.studio.timelineInstance(); })
      .function("setProperty", +[](Page& p, std::string object, std::string property, double v) {
        return toJs(p.studio.setProperty(object, property, v));
      })
      .function("setValue", +[](Page& p, std::string object, std::string property, double v, bool key) {
        return toJs(p.studio.setValue(object, property, v, key));
      })
      .function("propertyValue", +[](const Page& p, std::string object, std::string property) {
        return toJs(p.studio.propertyValue(object, property));
      })
      .function("setKey", +[](Page& p, std::string object, std::string property, double frame, double value,
                              std::string interpolation, double tension, double continuity, double bias) {
        return toJs(p.studio.setKey(object, property, frame, value, interpolation, tension, continuity, bias));
      })
      .function("deleteKey", +[](Page& p, std::string object, std::string property, double frame) {
        return toJs(p.studio.deleteKey(object, property, frame));
      })
      .function("moveKey", +[](Page& p, std::string object, std::string property, double from, double to) {
        return toJs(p.studio.moveKey(object, property, from, to));
      })
      .function("setFps", +[](Page& p, double fps) { return toJs(p.studio.setFps(fps)); })
      .function("setFrameCount", +[](Page& p, double n) { return toJs(p.studio.setFrameCount(n)); })
      .function("goToFrame", +[](Page& p, double f) { return p.studio.goToFrame(f); })
      .function("currentFrame", +[](const Page& p) { return p.studio.currentFrame(); })
      .function("goToKey", +[](Page& p, int direction) { return p.studio.goToKey(direction); })
      .function("setCameraView", +[](Page& p, bool on) { p.studio.setCameraView(on); })
      .function("cameraView", +[](const Page& p) { return p.studio.cameraView(); })
      .function("setOnion", +[](Page& p, double before, double after, double opacity) {
        p.studio.setOnion(before, after, opacity);
      })
      .function("play", +[](Page& p, double nowMs) { p.studio.play(nowMs); })
      .function("pause", +[](Page& p) { p.studio.pause(); })
      .function("setLoop", +[](Page& p, bool on) { p.studio.setLoop(on); })
      .function("playing", +[](const Page& p) { return p.studio.playing(); })
      .function("looping", +[](const Page& p) { return p.studio.looping(); })
      .function("tick", +[](Page& p, double nowMs) { return p.studio.tick(nowMs); })
      .function("removeMotionPath", +[](Page& p, std::string id) { return toJs(p.studio.removeMotionPath(id)); })
      .function("hasMotionPath", +[](const Page& p, std::string id) { return p.studio.hasMotionPath(id); })
      .function("instancePositionAt", +[](const Page& p, std::string id, double frame) {
        Result<Vec2> at = p.studio.instancePositionAt(id, frame);
        return at ? toJs(Result<std::vector<double>>(std::vector<double>{at.value().x, at.value().y}))
                  : toJs(Result<std::vector<double>>(at.refusal()));
      });
}

}  // namespace ink
