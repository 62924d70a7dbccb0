#pragma once
// Sederberg-Parry free-form deformation in the plane: a lattice of (cellsX+1) x (cellsY+1)
// points over a box; a point at local coordinates (s, t) of the box goes to
// sum_i sum_j B_i^cellsX(s) B_j^cellsY(t) P_ij (tensor-product Bernstein polynomials).
#include <span>
#include <vector>

#include "core/geom/vec2.hpp"

namespace ink {

struct FfdGrid {
  Vec2 min{0, 0}, max{1, 1};  // the box the lattice was laid over (rest state)
  int cellsX = 1, cellsY = 1;
  /// Lattice points P_ij, row by row from min.y: points[j * (cellsX + 1) + i].
  std::vector<Vec2> points;
  Vec2 at(int i, int j) const { return points[std::size_t(j) * std::size_t(cellsX + 1) + std::size_t(i)]; }
};

/// The undeformed lattice over [min, max]: P_ij evenly spaced (it maps every point to itself).
/// A degenerate box (zero width or height) is widened to 1 scene px about its centre.
FfdGrid restGrid(Vec2 min, Vec2 max, int cellsX, int cellsY);

/// Where `p` goes through the deformed lattice. Points outside the box are left where they are.
Vec2 deformPoint(const FfdGrid& grid, Vec2 p);
/// deformPoint for many points in place (the fast path: used for previews at 60 fps).
void deformPoints(const FfdGrid& grid, std::span<Vec2> points);

}  // namespace ink
