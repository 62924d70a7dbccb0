#pragma once
// One channel as seen by the extremes: the distinct values they sit at, and how a query value
// falls between them (linear or smooth weights, clamping, yaw wrap-around).
#include <cstddef>
#include <utility>
#include <vector>

namespace ink {

/// (node, weight) pairs; nodes index ChannelAxis's distinct values.
using NodeWeights = std::vector<std::pair<std::size_t, double>>;

class ChannelAxis {
 public:
  static constexpr double kTolerance = 1e-9;  // values closer than this are the same node

  /// The distinct values (yaw taken mod 360). A periodic axis wraps when the extremes go round:
  /// when no gap between neighbouring values (the one across 0/360 included) exceeds 180
  /// degrees. Otherwise the largest gap is uncovered and queries in it clamp to its nearer end.
  static ChannelAxis make(const std::vector<double>& values, bool periodic);

  std::size_t size() const { return nodes_.size(); }
  double value(std::size_t node) const { return nodes_[node]; }
  bool periodic() const { return periodic_; }
  bool wraps() const { return wraps_; }
  /// The node at value v (within kTolerance), or size() when there is none.
  std::size_t nodeOf(double v) const;
  /// Length of the covered range (degrees for yaw: 360 when it wraps).
  double spread() const;
  /// q on a line where the nodes increase without a seam: a periodic axis is cut in the middle
  /// of its largest gap. Non-periodic axes return q.
  double unroll(double q) const;
  double unrolledValue(std::size_t node) const;
  /// Distance between two values along the channel (shorter way round for yaw).
  double distance(double a, double b) const;

  /// The two neighbouring nodes of q with linear weights (one node with weight 1 on a node or
  /// when clamped).
  void linear(double q, NodeWeights& out) const;
  /// Cubic Hermite weights through the nodes with Catmull-Rom tangents over the real spacing
  /// (tangent at a node = difference of its neighbours over their channel distance; one-sided
  /// at clamped ends): passes through every node, continuous first derivative in the channel
  /// value. Up to 4 nodes; equals linear with 2 nodes that do not wrap.
  void smooth(double q, NodeWeights& out) const;

 private:
  struct Bracket {
    std::size_t k0, k1;  // unrolled positions
    double t;            // 0 at k0, 1 at k1
  };
  Bracket bracket(double q) const;
  double normalised(double v) const;

  std::vector<double> nodes_;     // sorted distinct values
  std::vector<std::size_t> order_;  // unrolled position -> node
  std::vector<double> unrolled_;  // unrolled position -> increasing value
  bool periodic_ = false, wraps_ = false;
};

}  // namespace ink
