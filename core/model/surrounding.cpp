#include "core/model/surrounding.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
constexpr double kBarycentricSlack = 1e-12;
}

std::vector<double> Surroundings::sanitised(const std::vector<double>& coords) const {
  std::vector<double> q(defaults_);
  for (std::size_t d = 0; d < q.size() && d < coords.size(); ++d)
    if (std::isfinite(coords[d])) q[d] = coords[d];
  return q;
}

void Surroundings::build(const Model& model) {
  *this = Surroundings{};
  for (const Channel& c : model.channels) {
    periodic_.push_back(c.periodic());
    defaults_.push_back(std::isfinite(c.defaultValue) ? c.defaultValue : 0.0);
  }
  std::vector<Point> points;
  std::vector<std::size_t> extremes;
  for (std::size_t e = 0; e < model.extremes.size(); ++e) {
    points.push_back(sanitised(model.extremes[e].coords));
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
    }
    std::vector<Vec2> plain;
    for (const Point& p : repPoints_) plain.push_back(plane(p));
    triangulation_ = delaunay(plain);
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

Vec2 Surroundings::plane(const Point& q) const {
  return {axes_[active_[0]].unroll(q[active_[0]]) * planeScale_.x,
          axes_[active_[1]].unroll(q[active_[1]]) * planeScale_.y};
}

std::vector<ExtremeWeight> Surroundings::weights(const Point& q, bool smooth) const {
  if (mode_ == Mode::Empty) return {};
  for (std::size_t r = 0; r < repPoints_.size(); ++r) {
    bool at = true;
    for (std::size_t d : active_) at = at && axes_[d].distance(q[d], repPoints_[r][d]) <= ChannelAxis::kTolerance;
    if (at) return {{repExtremes_[r], 1.0}};
  }
  switch (mode_) {
    case Mode::Grid: return gridWeights(q, smooth);
    case Mode::Triangles: return triangleWeights(q);
    case Mode::Line: return lineWeights(q);
    case Mode::Slices: return sliceWeights(q, smooth);
    default: return {{repExtremes_[0], 1.0}};
  }
}

std::vector<ExtremeWeight> Surroundings::gridWeights(const Point& q, bool smooth) const {
  std::vector<ExtremeWeight> out{{0, 1.0}};  // flat index, weight
  std::size_t stride = 1;
  NodeWeights nodes;
  for (std::size_t d : active_) {
    nodes.clear();
    if (smooth) axes_[d].smooth(q[d], nodes);
    else axes_[d].linear(q[d], nodes);
    std::vector<ExtremeWeight> next;
    for (const ExtremeWeight& w : out)
      for (auto [node, nw] : nodes)
        if (w.weight * nw != 0.0) next.push_back({w.extreme + node * stride, w.weight * nw});
    out = std::move(next);
    stride *= axes_[d].size();
  }
  for (ExtremeWeight& w : out) w.extreme = corners_[w.extreme];
  return out;
}

std::vector<ExtremeWeight> Surroundings::triangleWeights(const Point& q) const {
  Vec2 p = plane(q);
  const auto& pts = triangulation_.points;
  for (const auto& t : triangulation_.triangles) {
    Vec2 a = pts[t[0]], b = pts[t[1]], c = pts[t[2]];
    double area = orient(a, b, c);
    if (area <= 0) continue;
    double l[3] = {orient(p, b, c) / area, orient(a, p, c) / area, 0};
    l[2] = 1.0 - l[0] - l[1];
    if (l[0] < -kBarycentricSlack || l[1] < -kBarycentricSlack || l[2] < -kBarycentricSlack) continue;
    double sum = 0;
    for (double& v : l) v = std::max(v, 0.0), sum += v;
    std::vector<ExtremeWeight> out;
    for (int k = 0; k < 3; ++k)
      if (l[k] > 0) out.push_back({repExtremes_[t[k]], l[k] / sum});
    return out;
  }
  // Outside: the nearest point of the triangulated region's outline.
  double best = INFINITY, bestT = 0;
  std::pair<std::size_t, std::size_t> edge{0, 0};
  for (const auto& e : boundary_) {
    Vec2 a = pts[e.first], ab = pts[e.second] - a;
    double len2 = glm::dot(ab, ab), t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    double d = glm::length(p - (a + t * ab));
    if (d < best) best = d, bestT = t, edge = e;
  }
  std::vector<ExtremeWeight> out;
  if (bestT < 1) out.push_back({repExtremes_[edge.first], 1.0 - bestT});
  if (bestT > 0) out.push_back({repExtremes_[edge.second], bestT});
  return out;
}

std::vector<ExtremeWeight> Surroundings::lineWeights(const Point& q) const {
  NodeWeights nodes;
  line_.linear(glm::dot(plane(q) - lineOrigin_, lineDirection_), nodes);
  std::vector<ExtremeWeight> out;
  for (auto [node, w] : nodes) out.push_back({repExtremes_[lineNodes_[node]], w});
  return out;
}

std::vector<ExtremeWeight> Surroundings::sliceWeights(const Point& q, bool smooth) const {
  std::size_t best = 0;
  double bestDistance = INFINITY;
  for (std::size_t g = 0; g < sliceKeys_.size(); ++g) {
    double sum = 0;
    for (std::size_t d : sliceAxes_) {
      double spread = axes_[d].spread();
      double x = axes_[d].distance(q[d], sliceKeys_[g][d]) / (spread > 0 ? spread : 1.0);
      sum += x * x;
    }
    if (sum < bestDistance) bestDistance = sum, best = g;
  }
  return slices_[best].weights(q, smooth);
}

Blend Surroundings::linear(const std::vector<double>& coords) const {
  Blend b;
  b.weights = weights(sanitised(coords), false);
  double top = -INFINITY;
  for (const ExtremeWeight& w : b.weights)
    if (w.weight > top || (w.weight == top && w.extreme < b.nearest)) top = w.weight, b.nearest = w.extreme;
  return b;
}

std::vector<ExtremeWeight> Surroundings::smooth(const std::vector<double>& coords) const {
  return weights(sanitised(coords), true);
}

}  // namespace ink
