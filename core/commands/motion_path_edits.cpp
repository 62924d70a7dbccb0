#include "core/commands/motion_path_edits.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "core/anim/motion_path_fit.hpp"
#include "core/anim/track_edit.hpp"
#include "core/commands/scene_edits.hpp"

namespace ink {

namespace {

bool hasInstance(const Document& doc, const std::string& id) {
  for (const Instance& i : doc.scene.instances)
    if (i.id == id) return true;
  return false;
}

bool hasPositionKeys(const Timeline& tl, const std::string& instance) {
  for (const char* p : {"position.x", "position.y"})
    if (const Track* t = tl.find({instance, p}); t && t->animates()) return true;
  return false;
}

// Keys the instance at the path's start on the first frame and its end on the last.
void keyAlongPath(Timeline& tl, const std::string& instance, const std::vector<Vec2>& curve) {
  const double last = std::max(0, tl.frameCount - 1);
  for (int axis = 0; axis < 2; ++axis) {
    const TrackTarget target{instance, axis == 0 ? "position.x" : "position.y"};
    Track* track = nullptr;
    for (Track& t : tl.tracks)
      if (t.target == target) track = &t;
    if (!track) {
      tl.tracks.push_back({target, {}});
      track = &tl.tracks.back();
    }
    Key a, b;
    a.frame = 0, a.value = axis == 0 ? curve.front().x : curve.front().y;
    b.frame = last, b.value = axis == 0 ? curve.back().x : curve.back().y;
    setKey(*track, a);
    if (last > 0) setKey(*track, b);
  }
}

}  // namespace

Vec2 pathAnchor(const Document& doc, const std::string& instance) {
  const Instance* in = nullptr;
  for (const Instance& i : doc.scene.instances)
    if (i.id == instance) in = &i;
  if (!in) return {0, 0};
  for (const DocumentModel& m : doc.models) {
    if (m.id != in->modelId || m.extremes.empty()) continue;
    Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (const Stroke& c : m.extremes.front().curves)
      for (Vec2 p : c.path.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo.x <= hi.x && std::isfinite(lo.x + hi.x + lo.y + hi.y)) return (lo + hi) * 0.5;
  }
  return {0, 0};
}

EditPlan planSetMotionPath(const Document& doc, const std::string& instance, std::vector<Vec2> drawn,
                           double tolerance, const char* label) {
  if (!hasInstance(doc, instance)) return refuse("no instance " + instance + ": pick one in the timeline");
  Result<std::vector<Vec2>> curve = fitMotionCurve(drawn, tolerance);
  if (!curve) return curve.refusal();
  Timeline after = doc.timeline;
  std::erase_if(after.motionPaths, [&](const MotionPath& p) { return p.instance == instance; });
  if (!hasPositionKeys(after, instance)) keyAlongPath(after, instance, curve.value());
  after.motionPaths.push_back({instance, std::move(drawn), std::move(curve.value())});
  return planTimeline(doc, std::move(after), label);
}

EditPlan planRemoveMotionPath(const Document& doc, const std::string& instance) {
  if (!motionPathOf(doc.timeline.motionPaths, instance)) return refuse("instance " + instance + " has no path to remove");
  Timeline after = doc.timeline;
  std::erase_if(after.motionPaths, [&](const MotionPath& p) { return p.instance == instance; });
  return planTimeline(doc, std::move(after), "Remove path");
}

}  // namespace ink
