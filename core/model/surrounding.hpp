#pragma once
// Which extremes surround a point of channel space, precomputed per model: the active axes
// (channels along which the extremes differ), and either a grid of them (1 axis, or every
// combination of the values present: multilinear), a Delaunay triangulation (2 irregular axes:
// barycentric) or, for irregular sets in 3+ axes, slices (see docs/inbetweening.md).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/channel_axis.hpp"
#include "core/model/delaunay.hpp"
#include "core/model/inbetween.hpp"

namespace ink {

class Surroundings {
 public:
  void build(const Model& model);
  /// The linear blend (weights >= 0 summing to 1) and the nearest extreme.
  Blend linear(const std::vector<double>& coords) const;
  /// The Smooth mode's weights: Catmull-Rom/Hermite per axis on grids (weights may be negative,
  /// still summing to 1), linear otherwise.
  std::vector<ExtremeWeight> smooth(const std::vector<double>& coords) const;
  /// linear() and smooth() into memory the caller keeps (reused, no allocation once grown), for
  /// callers that ask thousands of times a frame (a tree's branches). Not for concurrent use of
  /// one Surroundings: the query's own memory is kept here too.
  void linearInto(const std::vector<double>& coords, Blend& out) const;
  void smoothInto(const std::vector<double>& coords, std::vector<ExtremeWeight>& out) const;

  const std::vector<std::size_t>& activeAxes() const { return active_; }
  bool isGrid() const { return mode_ == Mode::Grid; }

 private:
  enum class Mode { Empty, Single, Grid, Triangles, Line, Slices };
  using Point = std::vector<double>;  // one value per channel

  void buildFrom(const std::vector<Point>& points, const std::vector<std::size_t>& extremes);
  void sanitise(const std::vector<double>& coords, Point& q) const;
  void weights(const Point& q, bool smooth, std::vector<ExtremeWeight>& out) const;
  void gridWeights(const Point& q, bool smooth, std::vector<ExtremeWeight>& out) const;
  std::vector<ExtremeWeight> triangleWeights(const Point& q) const;
  std::vector<ExtremeWeight> lineWeights(const Point& q) const;
  std::size_t nearestSlice(const Point& q) const;  // Slices: the group q is nearest
  Vec2 plane(const Point& q) const;  // the two active axes, normalised, for triangles/lines

  Mode mode_ = Mode::Empty;
  std::vector<bool> periodic_;
  std::vector<double> defaults_;
  std::vector<Point> repPoints_;          // distinct points of the extremes
  std::vector<std::size_t> repExtremes_;  // the first extreme at each
  std::vector<std::size_t> active_;       // channel indices
  std::vector<ChannelAxis> axes_;         // per channel (all channels)
  // Grid: flat index over the active axes' nodes -> extreme.
  std::vector<std::size_t> corners_;
  // Triangles / Line: the reps in the normalised plane of the two active axes.
  Triangulation triangulation_;
  std::vector<std::size_t> triangleReps_;  // triangulation vertex -> rep (a wrapping yaw adds copies)
  std::vector<std::pair<std::size_t, std::size_t>> boundary_;
  Vec2 planeScale_{1, 1};
  int wrapAxis_ = -1;     // the plane axis of a yaw that goes round, if any
  double wrapSeam_ = 0;  // its seam (unrolled degrees): queries at or past it are one turn back
  Vec2 lineOrigin_{0, 0}, lineDirection_{1, 0};
  ChannelAxis line_;
  std::vector<std::size_t> lineNodes_;  // line node -> rep
  // Slices: the other active axes fixed at each group's values.
  std::vector<std::size_t> sliceAxes_;
  std::vector<Point> sliceKeys_;
  std::vector<Surroundings> slices_;
  // The at-an-extreme test: per active axis (in active_'s order) the distinct values of the
  // points on it; per point and active axis the index of its value there.
  std::vector<std::vector<double>> atValues_;
  std::vector<std::uint32_t> atOfPoint_;
  mutable std::vector<char> atNear_;  // per query: active axis x value, within the tolerance
  // Reused per query (linearInto, smoothInto).
  mutable Point query_;
  mutable std::vector<ExtremeWeight> next_;
  mutable NodeWeights nodes_;
};

}  // namespace ink
