// The per-frame weights of a model's surroundings; building them is in surrounding_build.cpp.
#include "core/model/surrounding.hpp"

#include <algorithm>
#include <cmath>

namespace ink {

namespace {
constexpr double kBarycentricSlack = 1e-12;
constexpr double kWrapShear = 1e-3;  // plane units of yaw per plane unit of the other axis

// One weight per extreme: a vertex and its copy one turn on (a wrapping yaw) are one extreme.
void addWeight(std::vector<ExtremeWeight>& out, std::size_t extreme, double w) {
  for (ExtremeWeight& x : out)
    if (x.extreme == extreme) return void(x.weight += w);
  out.push_back({extreme, w});
}
}  // namespace

std::vector<double> Surroundings::sanitised(const std::vector<double>& coords) const {
  std::vector<double> q(defaults_);
  for (std::size_t d = 0; d < q.size() && d < coords.size(); ++d)
    if (std::isfinite(coords[d])) q[d] = coords[d];
  return q;
}

Vec2 Surroundings::plane(const Point& q) const {
  Vec2 u{axes_[active_[0]].unroll(q[active_[0]]), axes_[active_[1]].unroll(q[active_[1]])};
  if (wrapAxis_ < 0) return u * planeScale_;
  if (u[wrapAxis_] >= wrapSeam_) u[wrapAxis_] -= 360.0;
  Vec2 p = u * planeScale_;
  // A slight shear along the yaw axis: four extremes on one circle (a rectangle of them) would
  // leave the Delaunay diagonal to insertion order, which can differ between the turn below the
  // seam and the copy above it; sheared, every turn takes the same one. Barycentric weights do
  // not change under an affine map, so only that choice does.
  p[wrapAxis_] += kWrapShear * p[1 - wrapAxis_];
  return p;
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
      if (l[k] > 0) addWeight(out, repExtremes_[triangleReps_[t[k]]], l[k] / sum);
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
  if (bestT < 1) addWeight(out, repExtremes_[triangleReps_[edge.first]], 1.0 - bestT);
  if (bestT > 0) addWeight(out, repExtremes_[triangleReps_[edge.second]], bestT);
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
