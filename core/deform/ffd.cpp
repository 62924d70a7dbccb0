#include "core/deform/ffd.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/common.hpp>

#include "core/deform/deform_settings.hpp"

namespace ink {

namespace {

constexpr int kMaxCells = DeformSettings::kMaxCells;

bool cellsInRange(int cells) { return cells >= 1 && cells <= kMaxCells; }

// The rest position of lattice point (i, j). restGrid and the evaluator both use this one
// formula, so an undeformed lattice has displacements of exactly zero.
Vec2 restPoint(Vec2 min, Vec2 max, int cellsX, int cellsY, int i, int j) {
  return {min.x + (max.x - min.x) * (double(i) / double(cellsX)),
          min.y + (max.y - min.y) * (double(j) / double(cellsY))};
}

// Binomial coefficients C(n, i) for n <= 32: exact in doubles (C(32, 16) < 2^53).
const std::array<double, kMaxCells + 1>& binomials(int n) {
  static const auto table = [] {
    std::array<std::array<double, kMaxCells + 1>, kMaxCells + 1> c{};
    for (int m = 0; m <= kMaxCells; ++m) {
      c[m][0] = c[m][m] = 1;
      for (int i = 1; i < m; ++i) c[m][i] = c[m - 1][i - 1] + c[m - 1][i];
    }
    return c;
  }();
  return table[std::size_t(n)];
}

// B_i^n(s) for i = 0..n. Every term is a product of non-negative factors (no cancellation),
// so the values are accurate to a few ulps for every n <= 32. The powers of s and 1 - s are two
// independent chains in one loop, and the products after them need no chain at all.
void bernstein(int n, double s, double* out) {
  std::array<double, kMaxCells + 1> sp, up;  // s^i and (1 - s)^i
  const double u = 1 - s;
  sp[0] = up[0] = 1;
  for (std::size_t k = 1; k <= std::size_t(n); ++k) sp[k] = sp[k - 1] * s, up[k] = up[k - 1] * u;
  const auto& c = binomials(n);
  for (std::size_t i = 0; i <= std::size_t(n); ++i) out[i] = c[i] * sp[i] * up[std::size_t(n) - i];
}

// Evaluates the lattice in displacement form: p + sum B_i(s) B_j(t) (P_ij - R_ij). This equals
// sum B_i B_j P_ij (Bernstein polynomials reproduce linear functions), but an undeformed lattice
// gives p back bit for bit and far-from-origin scenes keep their precision.
class LatticeEvaluator {
 public:
  explicit LatticeEvaluator(const FfdGrid& grid)
      : min_(grid.min), max_(grid.max), nx_(grid.cellsX), ny_(grid.cellsY) {
    valid_ = cellsInRange(nx_) && cellsInRange(ny_) &&
             grid.points.size() == std::size_t(nx_ + 1) * std::size_t(ny_ + 1) && max_.x > min_.x && max_.y > min_.y;
    if (!valid_) return;
    // Rows of interleaved (dx, dy) so the row sum below is one contiguous, vectorisable loop.
    offsets_.resize(grid.points.size() * 2);
    for (int j = 0; j <= ny_; ++j)
      for (int i = 0; i <= nx_; ++i) {
        Vec2 d = grid.at(i, j) - restPoint(grid.min, grid.max, nx_, ny_, i, j);
        std::size_t k = (std::size_t(j) * std::size_t(nx_ + 1) + std::size_t(i)) * 2;
        offsets_[k] = d.x;
        offsets_[k + 1] = d.y;
        moved_ = moved_ || d.x != 0 || d.y != 0;
      }
  }

  Vec2 apply(Vec2 p) const {
    if (!valid_ || !moved_) return p;
    double s = (p.x - min_.x) / (max_.x - min_.x), t = (p.y - min_.y) / (max_.y - min_.y);
    if (!(s >= 0 && s <= 1 && t >= 0 && t <= 1)) return p;  // outside (or NaN): left alone
    std::array<double, kMaxCells + 1> bs, bt;
    bernstein(nx_, s, bs.data());
    bernstein(ny_, t, bt.data());
    // Separable: blend the rows with B_j(t) into one row (one contiguous, vectorised loop per
    // row; the first row initialises it), then blend that row with B_i(s).
    const std::size_t rowLength = std::size_t(nx_ + 1) * 2;
    std::array<double, (kMaxCells + 1) * 2> row;
    {
      const double w = bt[0];
      const double* src = offsets_.data();
      for (std::size_t k = 0; k < rowLength; ++k) row[k] = w * src[k];
    }
    for (int j = 1; j <= ny_; ++j) {
      const double w = bt[std::size_t(j)];
      const double* src = offsets_.data() + std::size_t(j) * rowLength;
      for (std::size_t k = 0; k < rowLength; ++k) row[k] += w * src[k];
    }
    Vec2 d{0, 0};
    for (int i = 0; i <= nx_; ++i) {
      d.x += bs[std::size_t(i)] * row[std::size_t(i) * 2];
      d.y += bs[std::size_t(i)] * row[std::size_t(i) * 2 + 1];
    }
    return p + d;
  }

 private:
  Vec2 min_, max_;
  int nx_, ny_;
  bool valid_ = false, moved_ = false;
  std::vector<double> offsets_;
};

}  // namespace

FfdGrid restGrid(Vec2 min, Vec2 max, int cellsX, int cellsY) {
  FfdGrid grid;
  grid.cellsX = std::clamp(cellsX, 1, kMaxCells);
  grid.cellsY = std::clamp(cellsY, 1, kMaxCells);
  Vec2 lo = glm::min(min, max), hi = glm::max(min, max), centre = (lo + hi) * 0.5;
  // A flat selection (a straight vertical lamppost) still needs a box to lay the lattice over.
  if (!(hi.x - lo.x > 0)) lo.x = centre.x - 0.5, hi.x = centre.x + 0.5;
  if (!(hi.y - lo.y > 0)) lo.y = centre.y - 0.5, hi.y = centre.y + 0.5;
  grid.min = lo;
  grid.max = hi;
  grid.points.reserve(std::size_t(grid.cellsX + 1) * std::size_t(grid.cellsY + 1));
  for (int j = 0; j <= grid.cellsY; ++j)
    for (int i = 0; i <= grid.cellsX; ++i) grid.points.push_back(restPoint(lo, hi, grid.cellsX, grid.cellsY, i, j));
  return grid;
}

Vec2 deformPoint(const FfdGrid& grid, Vec2 p) { return LatticeEvaluator(grid).apply(p); }

void deformPoints(const FfdGrid& grid, std::span<Vec2> points) {
  LatticeEvaluator lattice(grid);
  for (Vec2& p : points) p = lattice.apply(p);
}

}  // namespace ink
