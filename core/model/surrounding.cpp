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

void Surroundings::sanitise(const std::vector<double>& coords, Point& q) const {
  q.assign(defaults_.begin(), defaults_.end());
  for (std::size_t d = 0; d < q.size() && d < coords.size(); ++d)
    if (std::isfinite(coords[d])) q[d] = coords[d];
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

void Surroundings::weights(const Point& q, bool smooth, std::vector<ExtremeWeight>& out) const {
  out.clear();
  if (mode_ == Mode::Empty) return;
  // At a point of an extreme: the first one within the tolerance on every active axis. Each
  // axis's distances are taken once per distinct value, not once per point.
  // An axis with no value near the query rules every point out (the usual case: most queries
  // fall between the extremes), so the points are looked at only when each axis has one.
  const std::size_t axes = active_.size(), stride = axes > 0 ? atNear_.size() / axes : 0;
  bool possible = true;
  for (std::size_t k = 0; k < axes && possible; ++k) {
    const std::vector<double>& values = atValues_[k];
    const double x = q[active_[k]];
    bool any = false;
    for (std::size_t i = 0; i < values.size(); ++i) {
      const bool near = axes_[active_[k]].distance(x, values[i]) <= ChannelAxis::kTolerance;
      atNear_[k * stride + i] = near;
      any = any || near;
    }
    possible = any;
  }
  for (std::size_t r = 0; possible && r < repPoints_.size(); ++r) {
    bool at = true;
    for (std::size_t k = 0; k < axes && at; ++k) at = atNear_[k * stride + atOfPoint_[r * axes + k]];
    if (at) return void(out.push_back({repExtremes_[r], 1.0}));
  }
  switch (mode_) {
    case Mode::Grid: return gridWeights(q, smooth, out);
    case Mode::Triangles: out = triangleWeights(q); return;
    case Mode::Line: out = lineWeights(q); return;
    case Mode::Slices: slices_[nearestSlice(q)].weights(q, smooth, out); return;
    default: out.push_back({repExtremes_[0], 1.0});
  }
}

void Surroundings::gridWeights(const Point& q, bool smooth, std::vector<ExtremeWeight>& out) const {
  if (!smooth && active_.size() == 2) {
    // Two axes, linear (yaw and pitch, as a tree's elements have): what the loop below gives,
    // the products in its order (1·w is w), without its lists of partial weights.
    const std::size_t d0 = active_[0], d1 = active_[1], stride = axes_[d0].size();
    nodes_.clear();
    axes_[d0].linear(q[d0], nodes_);
    std::pair<std::size_t, double> first[2];
    const std::size_t n0 = std::min<std::size_t>(nodes_.size(), 2);  // linear gives at most two
    std::copy_n(nodes_.begin(), n0, first);
    nodes_.clear();
    axes_[d1].linear(q[d1], nodes_);
    out.clear();
    for (std::size_t i = 0; i < n0; ++i) {
      const double w0 = 1.0 * first[i].second;
      if (w0 == 0.0) continue;
      for (auto [node, nw] : nodes_)
        if (w0 * nw != 0.0) out.push_back({corners_[first[i].first + node * stride], w0 * nw});
    }
    return;
  }
  out.assign(1, {0, 1.0});  // flat index, weight
  std::size_t stride = 1;
  for (std::size_t d : active_) {
    nodes_.clear();
    if (smooth) axes_[d].smooth(q[d], nodes_);
    else axes_[d].linear(q[d], nodes_);
    next_.clear();
    for (const ExtremeWeight& w : out)
      for (auto [node, nw] : nodes_)
        if (w.weight * nw != 0.0) next_.push_back({w.extreme + node * stride, w.weight * nw});
    out.swap(next_);
    stride *= axes_[d].size();
  }
  for (ExtremeWeight& w : out) w.extreme = corners_[w.extreme];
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

std::size_t Surroundings::nearestSlice(const Point& q) const {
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
  return best;
}

Blend Surroundings::linear(const std::vector<double>& coords) const {
  Blend b;
  linearInto(coords, b);
  return b;
}

std::vector<ExtremeWeight> Surroundings::smooth(const std::vector<double>& coords) const {
  std::vector<ExtremeWeight> out;
  smoothInto(coords, out);
  return out;
}

void Surroundings::linearInto(const std::vector<double>& coords, Blend& b) const {
  sanitise(coords, query_);
  weights(query_, false, b.weights);
  b.nearest = 0;
  double top = -INFINITY;
  for (const ExtremeWeight& w : b.weights)
    if (w.weight > top || (w.weight == top && w.extreme < b.nearest)) top = w.weight, b.nearest = w.extreme;
}

void Surroundings::smoothInto(const std::vector<double>& coords, std::vector<ExtremeWeight>& out) const {
  sanitise(coords, query_);
  weights(query_, true, out);
}

}  // namespace ink
