#include "core/anim/motion_path_fit.hpp"

#include <cmath>

#include "core/anim/motion_path.hpp"
#include "core/stroke/online_fitter.hpp"

namespace ink {

Result<std::vector<Vec2>> fitMotionCurve(const std::vector<Vec2>& drawn, double tolerance) {
  if (drawn.size() > kMaxMotionPathPoints)
    return refuse("a path is drawn with at most " + std::to_string(kMaxMotionPathPoints) + " points, got " +
                  std::to_string(drawn.size()));
  for (Vec2 p : drawn)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > kMaxMotionPathExtent ||
        std::abs(p.y) > kMaxMotionPathExtent)
      return refuse("a path's points are finite numbers within ±1000000 scene px");
  FitSettings fit;
  fit.tolerance = std::isfinite(tolerance) && tolerance > 0 ? tolerance : 1.0;
  PressureCurve constant;
  constant.enabled = false;
  OnlineFitter fitter(fit, constant, Device::Pen);
  double ms = 0;
  for (Vec2 p : drawn) {
    Sample s;
    s.x = p.x, s.y = p.y, s.time = ms;
    ms += 8;
    fitter.add(s);
  }
  fitter.finish();
  std::vector<Vec2> curve = fitter.committed().points;
  if (curve.size() < 4) return refuse("a path is a line: draw it, not a dot");
  if (std::string why = motionCurveProblem(curve); !why.empty()) return refuse(why);
  return curve;
}

}  // namespace ink
