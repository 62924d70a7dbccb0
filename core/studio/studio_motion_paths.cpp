// Drawn arcs of motion in the studio: taken away, asked about, and shown in the camera view as
// spacing charts (core/anim/motion_chart.hpp) over the picture.
#include "core/anim/motion_chart.hpp"
#include "core/anim/scene_at_frame.hpp"
#include "core/commands/motion_path_edits.hpp"
#include "core/studio/studio.hpp"

namespace ink {

namespace {

constexpr Rgba kPathInk{0.85f, 0.3f, 0.55f, 0.9f};      // thin line and ticks
constexpr Rgba kFrameDot{0.85f, 0.3f, 0.55f, 0.75f};    // one per frame
constexpr Rgba kShownFrame{1.0f, 0.55f, 0.0f, 1.0f};    // the frame on the paper
constexpr double kTickCss = 7;                          // half a key's tick, CSS px

}  // namespace

Result<> Studio::removeMotionPath(const std::string& instanceId) {
  return done(editor_.removeMotionPath(instanceId));
}

bool Studio::hasMotionPath(const std::string& instanceId) const {
  return motionPathOf(document().timeline.motionPaths, instanceId) != nullptr;
}

Result<Vec2> Studio::instancePositionAt(const std::string& instanceId, double frame) const {
  if (!std::isfinite(frame)) return refuse("a frame is a number");
  const Scene at = sceneAtFrame(document().scene, document().timeline, frame);
  for (const Instance& i : at.instances)
    if (i.id == instanceId) return Vec2{i.position.x, i.position.y};
  return refuse("no instance " + instanceId);
}

void Studio::addMotionCharts(Overlay& out) const {
  const Document& doc = document();
  const double tick = editor_.view().zoom > 0 ? kTickCss / editor_.view().zoom : kTickCss;
  for (const MotionPath& path : doc.timeline.motionPaths) {
    const MotionChart chart =
        motionChart(doc.scene, doc.timeline, path, playhead_.frame(), pathAnchor(doc, path.instance));
    if (chart.line.empty()) continue;
    out.lines.push_back({chart.line, false, 1.25f, kPathInk, false});
    for (const MotionChart::Tick& k : chart.keys)
      out.lines.push_back({{k.at - k.across * tick, k.at + k.across * tick}, false, 2.0f, kPathInk, false});
    for (std::size_t i = 0; i < chart.frames.size(); ++i) {
      const bool shown = int(i) == chart.currentFrame;
      out.handles.push_back({chart.frames[i], shown ? 8.0f : 4.0f, HandleShape::Circle, shown ? kShownFrame : kFrameDot});
    }
  }
}

}  // namespace ink
