#include "core/studio/scene_info.hpp"

#include "core/anim/key_names.hpp"

namespace ink {
namespace {

std::array<double, 3> xyz(const glm::dvec3& p) { return {p.x, p.y, p.z}; }
std::array<double, 3> angles(const Orientation& o) { return {o.yaw, o.pitch, o.roll}; }

}  // namespace

SceneInfo infoOf(const Scene& scene) {
  SceneInfo info;
  for (const Instance& i : scene.instances)
    info.instances.push_back({i.id, i.modelId, xyz(i.position), angles(i.orientation)});
  const CameraOutput& o = scene.camera.output;
  info.camera = {xyz(scene.camera.position), angles(scene.camera.orientation), scene.camera.zoom,
                 {o.width, o.height, std::string(toName(o.background)), o.safeArea}};
  return info;
}

TimelineInfo infoOf(const Timeline& timeline) {
  TimelineInfo info{timeline.fps, timeline.frameCount, {}, {}};
  for (const MotionPath& m : timeline.motionPaths) info.motionPaths.push_back(m.instance);
  for (const Track& t : timeline.tracks) {
    TrackInfo& track = info.tracks.emplace_back(TrackInfo{t.target.object, t.target.property, {}});
    for (const Key& k : t.keys)
      track.keys.push_back({k.frame, k.value, std::string(toName(k.interpolation)), k.tension, k.continuity, k.bias});
  }
  return info;
}

}  // namespace ink
