#include "core/anim/motion_chart.hpp"

#include <algorithm>
#include <cmath>

#include "core/anim/anchor_placement.hpp"
#include "core/anim/projection.hpp"
#include "core/anim/scene_at_frame.hpp"

namespace ink {

MotionChart motionChart(const Scene& scene, const Timeline& timeline, const MotionPath& path, double frame,
                        Vec2 anchor) {
  MotionChart chart;
  chart.instance = path.instance;
  const Instance* rest = nullptr;
  for (const Instance& i : scene.instances)
    if (i.id == path.instance) rest = &i;
  if (!rest || !motionCurveProblem(path.curve).empty()) return chart;
  const Scene now = sceneAtFrame(scene, timeline, frame);
  Instance placed = *rest;
  for (const Instance& i : now.instances)
    if (i.id == path.instance) placed = i;
  const CameraView view = cameraView(now.camera);
  auto seen = [&](Vec2 p, Vec2& out) {
    // The anchor as the drawing would be placed with its origin at p, at this frame's depth:
    // scaled and turned on screen (the roll of an orbiting camera) like the picture shown.
    placed.position.x = p.x, placed.position.y = p.y;
    const std::optional<Vec2> q = placedAnchor(view, now.camera, placed, anchor);
    if (q) out = *q;
    return q.has_value();
  };
  const ArcLength arc(path.curve);
  // The line: points about every 2 scene px along the path (at most 4,000).
  const int steps = std::clamp(int(arc.length() / 2), 8, 4000);
  for (int k = 0; k <= steps; ++k) {
    Vec2 p;
    if (seen(arc.pointAt(arc.length() * k / steps), p)) chart.line.push_back(p);
  }
  if (chart.line.size() < 2) {
    chart.line.clear();
    return chart;
  }
  const std::vector<PathPlace> places = pathPlacesOf(arc, timeline, path, {rest->position.x, rest->position.y});
  for (const PathPlace& place : places) {
    Vec2 at, ahead;
    const Vec2 p = arc.pointAt(place.arc);
    if (!seen(p, at) || !seen(p + arc.directionAt(place.arc), ahead)) continue;
    Vec2 d = ahead - at;
    const double n = glm::length(d);
    d = n > 0 ? d / n : Vec2{1, 0};
    chart.keys.push_back({at, {-d.y, d.x}, place.frame});
  }
  if (places.empty()) return chart;
  const int first = int(std::ceil(places.front().frame)), last = int(std::floor(places.back().frame));
  for (int f = first; f <= last && f - first < 100'000; ++f) {
    Vec2 p;
    if (!seen(arc.pointAt(arcAtFrame(arc, places, f)), p)) continue;
    if (std::abs(f - frame) < 0.5) chart.currentFrame = int(chart.frames.size());
    chart.frames.push_back(p);
  }
  return chart;
}

}  // namespace ink
