// Building a model's surroundings (the channel axes, the triangulation of its extremes, the
// slices): once per edit of the models, so compiled for size in wasm (cmake/wasm.cmake);
// surrounding.cpp has the per-frame weights.
#include "core/model/surrounding.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

void Surroundings::build(const Model& model) {
  *this = Surroundings{};
  for (const Channel& c : model.channels) {
    periodic_.push_back(c.periodic());
    defaults_.push_back(std::isfinite(c.defaultValue) ? c.defaultValue : 0.0);
  }
  std::vector<Point> points;
  std::vector<std::size_t> extremes;
  for (std::size_t e = 0; e < model.extremes.size(); ++e) {
    sanitise(model.extremes[e].coords, points.emplace_back());
    extremes.push_back(e);
  }
  buildFrom(points, extremes);
}

void Surroundings::buildFrom(const std::vector<Point>& points, const std::vector<std::size_t>& extremes) {
  if (points.empty()) return;
  std::size_t dims = defaults_.size();
  axes_.clear();
  for (std::size_t d = 0; d < dims; ++d) {
    std::vector<double> values;
    for (const Point& p : points) values.push_back(p[d]);
    axes_.push_back(ChannelAxis::make(values, periodic_[d]));
  }
  // Distinct points: the first extreme at each node tuple represents it.
  std::vector<std::vector<std::size_t>> tuples;
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::size_t> tuple;
    for (std::size_t d = 0; d < dims; ++d) tuple.push_back(axes_[d].nodeOf(points[i][d]));
    if (std::find(tuples.begin(), tuples.end(), tuple) != tuples.end()) continue;
    tuples.push_back(tuple);
    repPoints_.push_back(points[i]);
    repExtremes_.push_back(extremes[i]);
  }
  for (std::size_t d = 0; d < dims; ++d)
    if (axes_[d].size() > 1) active_.push_back(d);
  // The at-an-extreme test's tables: each active axis's distinct values among the points, and
  // per point which of them it has on each active axis.
  atValues_.assign(active_.size(), {});
  atOfPoint_.clear();
  for (const Point& p : repPoints_)
    for (std::size_t k = 0; k < active_.size(); ++k) {
      std::vector<double>& values = atValues_[k];
      const double v = p[active_[k]];
      std::size_t i = 0;
      while (i < values.size() && !(values[i] == v)) ++i;
      if (i == values.size()) values.push_back(v);
      atOfPoint_.push_back(std::uint32_t(i));
    }
  std::size_t values = 0;
  for (const std::vector<double>& v : atValues_) values = std::max(values, v.size());
  atNear_.assign(active_.size() * values, 0);
  if (repPoints_.size() == 1) return void(mode_ = Mode::Single);

  std::size_t cells = 1;
  for (std::size_t d : active_) cells = std::min<std::size_t>(cells * axes_[d].size(), repPoints_.size() + 1);
  if (cells == repPoints_.size()) {
    mode_ = Mode::Grid;
    corners_.assign(cells, 0);
    for (std::size_t r = 0; r < tuples.size(); ++r) {
      std::size_t flat = 0, stride = 1;
      for (std::size_t d : active_) flat += tuples[r][d] * stride, stride *= axes_[d].size();
      corners_[flat] = repExtremes_[r];
    }
    return;
  }
  if (active_.size() == 2) {
    for (int a = 0; a < 2; ++a) {
      const ChannelAxis& axis = axes_[active_[a]];
      double lo = axis.unrolledValue(0), hi = lo;
      for (std::size_t n = 1; n < axis.size(); ++n)
        lo = std::min(lo, axis.unrolledValue(n)), hi = std::max(hi, axis.unrolledValue(n));
      planeScale_[a] = hi > lo ? 1.0 / (hi - lo) : 1.0;
      // A yaw that goes round: queries are placed in the turn that starts in the middle of the
      // largest gap, so neither side of that seam is at an end of what is triangulated.
      if (axis.wraps() && wrapAxis_ < 0) wrapAxis_ = a, wrapSeam_ = hi + 0.5 * (lo + 360.0 - hi);
    }
    std::vector<Vec2> plain;
    for (const Point& p : repPoints_) plain.push_back(plane(p));
    // With a yaw that goes round (no gap over 180 degrees) the extremes are triangulated with a
    // copy one turn either side, so a query across the seam (359 after 0) blends the extremes on
    // either side of it as the grid's bracket does, instead of taking the far end's outline.
    triangulation_ = delaunay(plain);
    triangleReps_.resize(plain.size());
    for (std::size_t r = 0; r < plain.size(); ++r) triangleReps_[r] = r;
    if (wrapAxis_ >= 0 && !triangulation_.triangles.empty()) {  // (collinear ones stay a line)
      std::vector<Vec2> triangulated = plain;
      Vec2 turn{0, 0};
      turn[wrapAxis_] = 360.0 * planeScale_[wrapAxis_];
      for (double k : {-1.0, 1.0})
        for (std::size_t r = 0; r < plain.size(); ++r) triangulated.push_back(plain[r] + k * turn), triangleReps_.push_back(r);
      triangulation_ = delaunay(triangulated);
    }
    if (!triangulation_.triangles.empty()) {
      mode_ = Mode::Triangles;
      boundary_ = triangulation_.boundary();
      return;
    }
    // All on one line: one axis along it.
    mode_ = Mode::Line;
    lineOrigin_ = plain[0];
    std::size_t far = 0;
    for (std::size_t i = 1; i < plain.size(); ++i)
      if (glm::length(plain[i] - plain[0]) > glm::length(plain[far] - plain[0])) far = i;
    lineDirection_ = glm::normalize(plain[far] - plain[0]);
    std::vector<double> s;
    for (Vec2 p : plain) s.push_back(glm::dot(p - lineOrigin_, lineDirection_));
    line_ = ChannelAxis::make(s, false);
    lineNodes_.assign(line_.size(), 0);
    for (std::size_t r = 0; r < s.size(); ++r) lineNodes_[line_.nodeOf(s[r])] = r;
    return;
  }
  // Irregular in 3+ axes: triangulate the two axes with the most distinct values, within the
  // slice of extremes that share the other axes' values nearest the query.
  mode_ = Mode::Slices;
  std::vector<std::size_t> byNodes = active_;
  std::stable_sort(byNodes.begin(), byNodes.end(),
                   [&](std::size_t a, std::size_t b) { return axes_[a].size() > axes_[b].size(); });
  sliceAxes_.assign(byNodes.begin() + 2, byNodes.end());
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t r = 0; r < repPoints_.size(); ++r) {
    std::size_t g = 0;
    for (; g < sliceKeys_.size(); ++g) {
      bool same = true;
      for (std::size_t d : sliceAxes_) same = same && tuples[r][d] == axes_[d].nodeOf(sliceKeys_[g][d]);
      if (same) break;
    }
    if (g == sliceKeys_.size()) sliceKeys_.push_back(repPoints_[r]), members.emplace_back();
    members[g].push_back(r);
  }
  for (const auto& group : members) {
    Surroundings slice;
    slice.periodic_ = periodic_;
    slice.defaults_ = defaults_;
    std::vector<Point> pts;
    std::vector<std::size_t> ext;
    for (std::size_t r : group) pts.push_back(repPoints_[r]), ext.push_back(repExtremes_[r]);
    slice.buildFrom(pts, ext);
    slices_.push_back(std::move(slice));
  }
}

}  // namespace ink
