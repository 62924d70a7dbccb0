#pragma once
// A stroke's raw samples as a polyline measured by arc length: where oversketch maps the ends of
// a new stroke onto an old one, and splices samples.
#include <vector>

#include "core/geom/box.hpp"
#include "core/geom/vec2.hpp"
#include "core/stroke/sample.hpp"

namespace ink {

class Polyline {
 public:
  explicit Polyline(const std::vector<Sample>& samples);
  /// Measures the samples appended to the vector since (it is only ever appended to, as a
  /// stroke being drawn): the same arcs as measuring it whole, for the new samples' cost.
  void extend();
  const std::vector<Sample>& samples() const { return samples_; }

  struct Projection {
    double arc = 0;       // arc length from the first sample to the nearest point
    double distance = 0;  // from the query point
    Vec2 point{0, 0};
    float pressure = 0.5f;  // interpolated between the two samples around the point
  };
  /// Nearest point of the polyline to q.
  Projection project(Vec2 q) const;
  /// Nearest point to q of segment i (samples i and i + 1).
  Projection projectOnto(Vec2 q, std::size_t i) const;
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  /// The point at arc length `arc` (clamped to the polyline).
  Vec2 pointAt(double arc) const;
  /// Whether q lies inside the polygon the samples outline (even-odd; closing edge implied).
  bool encloses(Vec2 q) const;
  /// Arc length at sample i.
  double arcAt(std::size_t i) const { return arc_[i]; }
  std::size_t size() const { return arc_.size(); }

 private:
  const std::vector<Sample>& samples_;
  std::vector<double> arc_;
};

}  // namespace ink
