#include "core/approx/surface_sheets.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace ink {

namespace {

constexpr std::size_t kMaxCellsPerSide = 512;

}  // namespace

SurfaceSheets::SurfaceSheets(const ApproxMesh& mesh) : mesh_(mesh) {
  const auto& v = mesh.vertices;
  const bool usable = !mesh.triangles.empty() && std::all_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const auto& t) {
    return t[0] < v.size() && t[1] < v.size() && t[2] < v.size();
  }) && mesh.normals.size() == v.size() && std::all_of(v.begin(), v.end(), [](const glm::vec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  });
  if (!usable) return;
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const glm::vec3& p : v) {
    lo = glm::min(lo, glm::dvec2(p.x, p.y));
    hi = glm::max(hi, glm::dvec2(p.x, p.y));
  }
  if (!(lo.x <= hi.x && lo.y <= hi.y) || !std::isfinite(hi.x - lo.x) || !std::isfinite(hi.y - lo.y)) return;
  const double area = std::max((hi.x - lo.x) * (hi.y - lo.y), 1e-12);
  cell_ = std::max(std::sqrt(area / double(mesh.triangles.size())), 1e-6);
  cell_ = std::max({cell_, (hi.x - lo.x) / kMaxCellsPerSide, (hi.y - lo.y) / kMaxCellsPerSide});
  lo_ = lo;
  columns_ = std::size_t((hi.x - lo.x) / cell_) + 1;
  rows_ = std::size_t((hi.y - lo.y) / cell_) + 1;
  // Two passes (count, then fill): one flat array of triangle indices per cell.
  first_.assign(columns_ * rows_ + 1, 0);
  auto cellsOf = [&](const std::array<std::uint32_t, 3>& t, auto&& each) {
    glm::dvec2 a(1e300), b(-1e300);
    for (std::uint32_t k : t) {
      a = glm::min(a, glm::dvec2(v[k].x, v[k].y));
      b = glm::max(b, glm::dvec2(v[k].x, v[k].y));
    }
    const std::size_t c0 = std::size_t((a.x - lo_.x) / cell_), c1 = std::min(columns_ - 1, std::size_t((b.x - lo_.x) / cell_));
    const std::size_t r0 = std::size_t((a.y - lo_.y) / cell_), r1 = std::min(rows_ - 1, std::size_t((b.y - lo_.y) / cell_));
    for (std::size_t r = r0; r <= r1; ++r)
      for (std::size_t c = c0; c <= c1; ++c) each(r * columns_ + c);
  };
  for (const auto& t : mesh.triangles) cellsOf(t, [&](std::size_t cell) { ++first_[cell + 1]; });
  for (std::size_t k = 1; k < first_.size(); ++k) first_[k] += first_[k - 1];
  triangles_.resize(first_.back());
  std::vector<std::uint32_t> next(first_.begin(), first_.end() - 1);
  for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i)
    cellsOf(mesh.triangles[i], [&](std::size_t cell) { triangles_[next[cell]++] = i; });
}

std::optional<SheetHit> SurfaceSheets::at(glm::dvec2 p, bool back) const {
  if (columns_ == 0 || !std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const double cx = (p.x - lo_.x) / cell_, cy = (p.y - lo_.y) / cell_;
  if (cx < 0 || cy < 0 || cx >= double(columns_) || cy >= double(rows_)) return std::nullopt;
  const std::size_t cell = std::size_t(cy) * columns_ + std::size_t(cx);
  std::optional<SheetHit> best;
  double bestZ = 0;
  const auto& v = mesh_.vertices;
  for (std::uint32_t k = first_[cell]; k < first_[cell + 1]; ++k) {
    const auto& t = mesh_.triangles[triangles_[k]];
    const glm::dvec3 a(v[t[0]]), b(v[t[1]]), c(v[t[2]]);
    // Barycentric coordinates of p in the triangle's projection on the drawing plane.
    const double d = (b.y - c.y) * (a.x - c.x) + (c.x - b.x) * (a.y - c.y);
    if (std::abs(d) < 1e-12) continue;
    const double wa = ((b.y - c.y) * (p.x - c.x) + (c.x - b.x) * (p.y - c.y)) / d;
    const double wb = ((c.y - a.y) * (p.x - c.x) + (a.x - c.x) * (p.y - c.y)) / d;
    const double wc = 1 - wa - wb;
    constexpr double kEdge = -1e-9;
    if (wa < kEdge || wb < kEdge || wc < kEdge) continue;
    const double z = wa * a.z + wb * b.z + wc * c.z;
    if (best && (back ? z <= bestZ : z >= bestZ)) continue;
    glm::dvec3 n = wa * glm::dvec3(mesh_.normals[t[0]]) + wb * glm::dvec3(mesh_.normals[t[1]]) +
                   wc * glm::dvec3(mesh_.normals[t[2]]);
    const double length = glm::length(n);
    n = length > 1e-12 ? n / length : glm::dvec3(0, 0, back ? 1 : -1);
    best = SheetHit{{p.x, p.y, z}, n};
    bestZ = z;
  }
  return best;
}

}  // namespace ink
