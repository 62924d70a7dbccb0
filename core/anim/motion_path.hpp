#pragma once
// A drawn arc of motion (dissertation 2.3 item 8): the path an instance travels along between
// its position keys. The path is a fitted cubic Bézier curve in the scene's x, y (scene px);
// the instance's depth (position.z) keeps its own track.
//
// Between two position keys the instance moves ALONG the path by arc length, with the keys'
// own easing: each key frame (a key on position.x or position.y) gets a place on the path,
// the nearest point of the path to where the key puts the instance, searched from the
// previous key's place onwards (keys in frame order never go back along the path); those
// places are interpolated as a track of arc lengths with the keys' interpolation (hold,
// linear, ease in/out, TCB), clamped to the path. Before the first key and after the last the
// instance holds. Without position keys the path moves nothing.
#include <optional>
#include <string>
#include <vector>

#include "core/anim/key.hpp"
#include "core/geom/vec2.hpp"

namespace ink {

struct Track;

/// The most points a path holds (drawn samples, and curve control points), and its widest
/// extent: what the file, the tool and the reader accept.
inline constexpr std::size_t kMaxMotionPathPoints = 20'000;
inline constexpr double kMaxMotionPathExtent = 1e6;  // scene px, |x| and |y|

struct MotionPath {
  std::string instance;      // the instance it belongs to
  std::vector<Vec2> drawn;   // the pen's points as drawn (scene px): what oversketch corrects
  std::vector<Vec2> curve;   // fitted cubic Bézier control points, 3n + 1 (scene px), n >= 1
  bool operator==(const MotionPath&) const = default;
};

/// Why these points cannot be a path's curve ("" when they can): at least one segment,
/// 3n + 1 finite points within kMaxMotionPathExtent, not all at one place.
std::string motionCurveProblem(const std::vector<Vec2>& curve);

/// The curve measured along its length: sample points with their arc length (each segment in
/// kStepsPerSegment pieces), so a place along it is found by arc length and back.
class ArcLength {
 public:
  static constexpr int kStepsPerSegment = 32;
  explicit ArcLength(const std::vector<Vec2>& curve);
  double length() const { return lengths_.empty() ? 0 : lengths_.back(); }
  /// The point at arc length s (clamped to 0 .. length()), on the curve itself.
  Vec2 pointAt(double s) const;
  /// The unit direction of travel at arc length s.
  Vec2 directionAt(double s) const;
  /// The arc length of the point of the path nearest to p among those at or after `from`.
  double nearest(Vec2 p, double from = 0) const;

 private:
  // segment index and parameter at arc length s
  std::pair<std::size_t, double> locate(double s) const;
  std::vector<Vec2> curve_;
  std::vector<Vec2> points_;     // sample points, kStepsPerSegment per segment + 1
  std::vector<double> lengths_;  // arc length at each sample point
};

/// One key frame's place on the path: the frame, its arc length, and the easing that leaves it.
struct PathPlace {
  double frame = 0;
  double arc = 0;
  Key easing;  // the position key at that frame (x's if both have one), for its interpolation
};

/// The places of the instance's position keys on the path, in frame order (see the top):
/// `x`, `y` its position tracks (either may be null or empty), `rest` its position without them.
std::vector<PathPlace> pathPlaces(const ArcLength& path, const Track* x, const Track* y, Vec2 rest);

/// Where the instance is at `frame`: on the path, between the places' arc lengths with their
/// easing; holding before the first and after the last. Nullopt without places.
std::optional<Vec2> positionOnPath(const ArcLength& path, const std::vector<PathPlace>& places, double frame);

/// The arc length at `frame` (the same interpolation, unclamped places clamped to the path).
double arcAtFrame(const ArcLength& path, const std::vector<PathPlace>& places, double frame);

/// The path of `instance` in `paths`, or null.
const MotionPath* motionPathOf(const std::vector<MotionPath>& paths, const std::string& instance);

}  // namespace ink
