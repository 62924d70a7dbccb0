#pragma once
// The robust variant of the viewpoint map (docs/faces.md, "Expressions for new viewpoints"):
// instead of a ratio per coordinate, the neutral's change from vp0 to vpk near each control
// point is fitted as a linear map (a full 2x2 matrix: a Jacobian) over the part's control points
// around it, weighted by nearness in the vp0 neutral. An emotion's displacement is carried
// through that map, so a point whose local coordinate is near zero is treated like its
// neighbours, and a displacement is never scaled by more than the neutral itself stretches there.
#include <cstdint>
#include <span>
#include <vector>

#include "core/geom/vec2.hpp"

namespace ink {

/// A 2x2 matrix, columns c0 and c1 (the images of the x and y axes).
struct Linear2 {
  Vec2 c0{1, 0}, c1{0, 1};
  Vec2 operator()(Vec2 d) const { return c0 * d.x + c1 * d.y; }
};

/// The neighbourhoods of a part's control points in the vp0 neutral: what every fit from that
/// neutral shares, whichever hint it is fitted to (built once, used for each hint).
class Neighbourhoods {
 public:
  explicit Neighbourhoods(std::span<const Vec2> from);
  /// One map per point: the local linear map from the neutral onto `to` (the same control
  /// points in the hint, as many). Each is a weighted least squares fit over the points within a
  /// radius of a third of the part's size, pulled (ridge) a little toward the part's own linear
  /// map so that a neighbourhood on a line still has a map across it; the part's map is pulled
  /// the same way toward its uniform scale. When `to` equals the neutral every map is the
  /// identity, so vp0's versions come back as drawn.
  std::vector<Linear2> maps(std::span<const Vec2> to) const;

 private:
  struct Neighbour {
    std::uint32_t index;
    double weight;
  };
  struct Around {  // one point's neighbourhood: its neighbours, their weighted mean and spread
    std::uint32_t first = 0, count = 0;
    double weight = 0;
    Vec2 mean{0};
    double xx = 0, xy = 0, yy = 0;
  };
  std::vector<Vec2> from_;
  std::vector<Neighbour> neighbours_;
  std::vector<Around> around_;
  Around whole_;
  double size_ = 0;
};

/// Neighbourhoods(from).maps(to).
std::vector<Linear2> localLinearMaps(std::span<const Vec2> from, std::span<const Vec2> to);

}  // namespace ink
