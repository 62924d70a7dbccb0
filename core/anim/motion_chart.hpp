#pragma once
// What the camera view shows of a motion path, as an animator's spacing chart: the path as a
// thin line, a tick across it at each key, a dot where the instance is at each whole frame
// between the first key and the last (close dots: slow, far apart: fast). In picture
// coordinates (core/anim/projection.hpp), seen by the camera at one frame, on the plane of the
// instance's depth at that frame.
#include <vector>

#include "core/anim/motion_path.hpp"
#include "core/anim/scene.hpp"
#include "core/anim/timeline.hpp"

namespace ink {

struct MotionChart {
  std::string instance;
  std::vector<Vec2> line;   // the path, picture px
  struct Tick {
    Vec2 at, across;        // on the path, and the unit direction across it (picture)
    double frame = 0;
  };
  std::vector<Tick> keys;
  std::vector<Vec2> frames; // one per whole frame from the first key to the last
  int currentFrame = -1;    // index into `frames` of the frame shown, or -1 outside the keys
};

/// The chart of `path` seen at `frame`, of the drawing's point `anchor` (model px) placed with
/// the origin on the path, scaled and turned as the drawing is (core/anim/anchor_placement.hpp):
/// the point of the picture whose travel it shows; empty (no line) when the path's curve is unusable,
/// its instance is missing, or the path lies behind the camera.
MotionChart motionChart(const Scene& scene, const Timeline& timeline, const MotionPath& path, double frame,
                        Vec2 anchor = {0, 0});

}  // namespace ink
