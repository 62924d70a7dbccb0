#include "core/editor/stroke_cut.hpp"

#include <algorithm>
#include <cmath>

#include "core/editor/path_cut.hpp"
#include "core/editor/stroke_geometry.hpp"

namespace ink {

bool EraserSweep::reaches(Vec2 p) const { return distanceToSegment(p, from, to) < radius; }

namespace {

struct Interval {
  double u0, u1;  // kept positions along the path (seg + t)
};

// Parameter where `reaches` flips between a and b (one inside, one outside), by bisection.
double boundary(const Cubic& c, double a, double b, const EraserSweep& sweep) {
  bool insideA = sweep.reaches(c.at(a));
  for (int it = 0; it < 30; ++it) {
    double m = 0.5 * (a + b);
    if (sweep.reaches(c.at(m)) == insideA) a = m; else b = m;
  }
  return 0.5 * (a + b);
}

// The kept (outside) intervals of the path, in order.
std::vector<Interval> keptIntervals(const StrokePath& path, const EraserSweep& sweep, bool& touched) {
  std::vector<Interval> kept;
  touched = false;
  std::size_t n = path.segmentCount();
  bool inside = sweep.reaches(path.points[0]);
  double start = 0;
  if (inside) touched = true;
  for (std::size_t i = 0; i < n; ++i) {
    Cubic c = path.segment(i);
    double poly = 0;
    for (int k = 0; k < 3; ++k) poly += glm::distance(c.p[k], c.p[k + 1]);
    int steps = std::clamp(int(std::ceil(poly / std::max(0.25 * sweep.radius, 0.5))), 4, 512);
    double prevT = 0;
    for (int k = 1; k <= steps; ++k) {
      double t = double(k) / steps;
      bool in = sweep.reaches(c.at(t));
      if (in != inside) {
        double u = double(i) + boundary(c, prevT, t, sweep);
        if (in) {
          kept.push_back({start, u});
          touched = true;
        } else {
          start = u;
        }
        inside = in;
      }
      prevT = t;
    }
  }
  if (!inside) kept.push_back({start, double(n)});
  return kept;
}

Stroke piece(const Stroke& s, const std::vector<double>& at, double u0, double u1) {
  Stroke p;
  p.device = s.device;
  p.fit = s.fit;
  p.style = s.style;
  p.closed = false;
  p.path = subPath(s.path, u0, u1);
  for (std::size_t i = 0; i < s.samples.size(); ++i)
    if (at[i] >= u0 && at[i] <= u1) p.samples.push_back(s.samples[i]);
  if (!p.samples.empty()) {
    double t0 = p.samples.front().time;
    for (Sample& x : p.samples) x.time -= t0;
  }
  return p;
}

}  // namespace

std::vector<Stroke> cutStroke(const Stroke& s, const EraserSweep& sweep, double minLength) {
  if (s.path.empty()) return {s};
  if (s.path.segmentCount() == 0) {
    if (sweep.reaches(s.path.points[0])) return {};
    return {s};
  }
  bool touched = false;
  std::vector<Interval> kept = keptIntervals(s.path, sweep, touched);
  if (!touched) return {s};
  // A closed stroke cut open: the piece through its start/end point is one piece.
  std::size_t n = s.path.segmentCount();
  bool wrap = s.closed && kept.size() >= 2 && kept.front().u0 <= 0 && kept.back().u1 >= double(n);
  std::vector<double> at = samplePositions(s.path, s.samples);
  std::vector<Stroke> out;
  for (std::size_t k = wrap ? 1 : 0; k < kept.size(); ++k) {
    Stroke p = piece(s, at, kept[k].u0, kept[k].u1);
    if (wrap && k + 1 == kept.size()) {
      Stroke head = piece(s, at, kept.front().u0, kept.front().u1);
      StrokePath& path = p.path;
      for (std::size_t i = 1; i < head.path.points.size(); ++i) {
        path.points.push_back(head.path.points[i]);
        path.widths.push_back(head.path.widths[i]);
        path.alphas.push_back(head.path.alphas[i]);
      }
      double shift = p.samples.empty() ? 0 : p.samples.back().time + 4.0;
      for (Sample x : head.samples) {
        x.time += shift;
        p.samples.push_back(x);
      }
    }
    if (pathLength(p.path) >= minLength) out.push_back(std::move(p));
  }
  return out;
}

}  // namespace ink
