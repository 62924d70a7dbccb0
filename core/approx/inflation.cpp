#include "core/approx/inflation.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/approx/delaunay.hpp"
#include "core/approx/outline.hpp"

namespace ink {

namespace {

using Tri = std::array<std::uint32_t, 3>;

double cross2(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }
std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t(a) << 32 | b) : (std::uint64_t(b) << 32 | a);
}

// The flat layout: the rim's points (the first `rim` of `points`, in order around the
// outline), a ring just inside it and a triangular lattice filling the rest.
struct Flat {
  std::vector<glm::dvec2> points;
  std::size_t rim = 0;
  std::vector<Tri> triangles;
};

void addInterior(double h, Flat& flat) {
  const std::vector<glm::dvec2> rim(flat.points.begin(), flat.points.begin() + flat.rim);
  // A ring at a third of the spacing inside the rim: the height rises steeply there.
  const double ring = h / 3;
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const glm::dvec2 t = rim[(i + 1) % rim.size()] - rim[(i + rim.size() - 1) % rim.size()];
    const double len = glm::length(t);
    if (!(len > 0)) continue;
    const glm::dvec2 q = rim[i] + ring * glm::dvec2{-t.y, t.x} / len;
    if (insideOutline(rim, q) && distanceToOutline(rim, q) > 0.8 * ring) flat.points.push_back(q);
  }
  glm::dvec2 lo = rim[0], hi = rim[0];
  for (glm::dvec2 q : rim) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const double dy = h * std::sqrt(3.0) / 2;
  int row = 0;
  for (double y = lo.y + dy / 2; y < hi.y; y += dy, ++row)
    for (double x = lo.x + (row % 2 ? h / 2 : 0); x < hi.x; x += h) {
      const glm::dvec2 q{x, y};
      if (insideOutline(rim, q) && distanceToOutline(rim, q) > 0.75 * h) flat.points.push_back(q);
    }
}

// Triangles of the Delaunay triangulation inside the outline, when they cover it as a disc
// whose border is exactly the rim's edges; otherwise the rim edges that went missing and the
// middles of chords between rim points (the sheets share the rim: a chord would join them).
bool keepInside(Flat& flat, std::vector<std::size_t>& missing, std::vector<glm::dvec2>& chords) {
  const std::vector<glm::dvec2> rim(flat.points.begin(), flat.points.begin() + flat.rim);
  std::vector<Tri> all = triangulatePoints(flat.points);
  flat.triangles.clear();
  std::unordered_map<std::uint64_t, int> uses;
  for (const Tri& t : all) {
    const glm::dvec2 c = (flat.points[t[0]] + flat.points[t[1]] + flat.points[t[2]]) / 3.0;
    if (!insideOutline(rim, c)) continue;
    flat.triangles.push_back(t);
    for (int e = 0; e < 3; ++e) ++uses[edgeKey(t[e], t[(e + 1) % 3])];
  }
  missing.clear();
  chords.clear();
  for (const auto& [key, count] : uses) {
    const std::size_t i = key >> 32, j = key & 0xffffffffu;
    if (j < flat.rim && j != i + 1 && !(i == 0 && j == flat.rim - 1))
      chords.push_back((flat.points[i] + flat.points[j]) / 2.0);
  }
  std::size_t rimEdgesFound = 0;
  for (std::size_t i = 0; i < flat.rim; ++i) {
    auto it = uses.find(edgeKey(i, (i + 1) % flat.rim));
    if (it == uses.end() || it->second != 1) missing.push_back(i);
    else ++rimEdgesFound;
  }
  if (!missing.empty() || !chords.empty()) return false;
  std::size_t once = 0;
  for (const auto& [key, count] : uses) {
    if (count > 2) return false;
    if (count == 1) ++once;
  }
  return once == rimEdgesFound;
}

// Heights, distance-based: a point at distance d from the outline, inside a disc of radius W
// that fits in the region, lies on a round cross-section of that radius: z^2 = u = d (2W - d).
// The discs are the largest touching the outline where each vertex is nearest to it (the
// shrinking-ball construction of the medial axis), and a point takes the widest holding it.
// A circle gives a sphere, a band of half-width w a round tube, a narrow neck between wide
// blobs stays narrow. Then u is smoothed lightly, (M + t K) u' = M u (lumped mass M,
// cotangent stiffness K, u' = 0 on the rim, t half the spacing squared), so the steps
// between discs go and the form stays.
std::vector<double> distanceHeights(const Flat& flat, double h) {
  const std::size_t n = flat.points.size(), rim = flat.rim;
  std::vector<double> u(n, 0.0);
  if (n == rim) return u;
  const std::vector<glm::dvec2> outline(flat.points.begin(), flat.points.begin() + rim);
  std::vector<double> d(n, 0.0), radius(n, 0.0);
  std::vector<glm::dvec2> centre(n);
  for (std::size_t m = rim; m < n; ++m) {
    const glm::dvec2 q = nearestOnOutline(outline, flat.points[m]);
    d[m] = glm::length(flat.points[m] - q);
    radius[m] = d[m];
    centre[m] = flat.points[m];
    if (!(d[m] > 0)) continue;
    // The ball tangent at q grows along the inward normal until it meets the outline.
    const glm::dvec2 normal = (flat.points[m] - q) / d[m];
    double r = INFINITY;
    for (const glm::dvec2& b : outline) {
      const glm::dvec2 e = b - q;
      const double along = glm::dot(e, normal);
      if (along > 1e-12) r = std::min(r, glm::dot(e, e) / (2 * along));
    }
    if (std::isfinite(r) && r > d[m]) {
      radius[m] = r;
      centre[m] = q + r * normal;
    }
  }
  // Discs from the widest down: a point takes the first that holds it.
  std::vector<std::size_t> widest;
  for (std::size_t m = rim; m < n; ++m) widest.push_back(m);
  std::sort(widest.begin(), widest.end(), [&](std::size_t a, std::size_t b) { return radius[a] > radius[b]; });
  for (std::size_t p = rim; p < n; ++p) {
    double w = radius[p];
    for (std::size_t m : widest) {
      if (radius[m] <= w) break;
      const glm::dvec2 q = flat.points[p] - centre[m];
      if (glm::dot(q, q) < radius[m] * radius[m]) {
        w = radius[m];
        break;
      }
    }
    u[p] = d[p] * (2 * w - d[p]);
  }
  const std::size_t unknowns = n - rim;  // interior vertex i is unknown i - rim
  const double t = h * h / 2;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(unknowns);
  for (const Tri& tri : flat.triangles) {
    const glm::dvec2 p[3] = {flat.points[tri[0]], flat.points[tri[1]], flat.points[tri[2]]};
    const double area = std::abs(cross2(p[1] - p[0], p[2] - p[0])) / 2;
    if (!(area > 0)) continue;
    for (int k = 0; k < 3; ++k) {
      // The angle at corner k weighs the opposite edge (i, j).
      const std::uint32_t i = tri[(k + 1) % 3], j = tri[(k + 2) % 3];
      const glm::dvec2 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double w = t * glm::dot(a, b) / std::abs(cross2(a, b)) / 2;
      if (i >= rim) entries.emplace_back(i - rim, i - rim, w);
      if (j >= rim) entries.emplace_back(j - rim, j - rim, w);
      if (i >= rim && j >= rim) {
        entries.emplace_back(i - rim, j - rim, -w);
        entries.emplace_back(j - rim, i - rim, -w);
      }
      if (tri[k] >= rim) mass[tri[k] - rim] += area / 3;
    }
  }
  Eigen::VectorXd load(unknowns);
  for (std::size_t i = 0; i < unknowns; ++i) {
    entries.emplace_back(i, i, mass[i]);
    load[i] = mass[i] * u[rim + i];
  }
  Eigen::SparseMatrix<double> system(unknowns, unknowns);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  if (solver.info() != Eigen::Success) return u;
  const Eigen::VectorXd x = solver.solve(load);
  if (solver.info() != Eigen::Success) return u;
  for (std::size_t i = 0; i < unknowns; ++i) u[rim + i] = std::isfinite(x[i]) ? std::max(0.0, x[i]) : u[rim + i];
  return u;
}

}  // namespace

Result<ApproxMesh> inflateOutline(const std::vector<glm::dvec2>& outline, double depth, std::size_t detail) {
  // Work in a unit-sized frame: the triangulation's tests then behave the same at any size.
  glm::dvec2 lo = outline[0], hi = outline[0];
  for (glm::dvec2 q : outline) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const glm::dvec2 mid = (lo + hi) / 2.0;
  const double size = std::max(hi.x - lo.x, hi.y - lo.y);
  std::vector<glm::dvec2> unit;
  for (glm::dvec2 q : outline) unit.push_back((q - mid) / size);
  // Spacing h for about detail / 2 triangles a sheet: a lattice of area A gives 2A / (h^2
  // sqrt(3) / 2) triangles, the rim and its ring about 3 P / h more.
  const double area = signedArea(unit), length = perimeter(unit);
  const double a = 2 * area / (std::sqrt(3.0) / 2), b = 3 * length, c = double(detail) / 2;
  const double inverse = (-b + std::sqrt(b * b + 4 * a * c)) / (2 * a);
  const std::size_t rimCount = std::clamp<std::size_t>(std::size_t(length * inverse), 12, 4000);
  const double h = length / double(rimCount);

  Flat flat;
  flat.points = evenlySpaced(unit, rimCount);
  flat.rim = rimCount;
  std::vector<glm::dvec2> interior;
  {
    Flat probe = flat;
    addInterior(h, probe);
    interior.assign(probe.points.begin() + probe.rim, probe.points.end());
  }
  std::vector<std::size_t> missing;
  std::vector<glm::dvec2> chords;
  for (int round = 0;; ++round) {
    flat.points.resize(flat.rim);
    flat.points.insert(flat.points.end(), interior.begin(), interior.end());
    if (keepInside(flat, missing, chords)) break;
    interior.insert(interior.end(), chords.begin(), chords.end());
    if (round == 8 || (missing.empty() && chords.empty()) || flat.rim > 8000)
      return refuse("the outline is too thin or tangled to inflate: draw a rounder form");
    // A rim edge the triangulation skipped is split at its middle (conforming Delaunay).
    std::vector<glm::dvec2> rim;
    std::size_t m = 0;
    for (std::size_t i = 0; i < flat.rim; ++i) {
      rim.push_back(flat.points[i]);
      if (m < missing.size() && missing[m] == i) {
        rim.push_back((flat.points[i] + flat.points[(i + 1) % flat.rim]) / 2.0);
        ++m;
      }
    }
    flat.points = rim;
    flat.rim = rim.size();
  }

  const std::vector<double> u = distanceHeights(flat, h);
  ApproxMesh mesh;
  const std::size_t n = flat.points.size(), rim = flat.rim;
  // Vertices: the rim once (z = 0), then the front sheet's interior, then the back's.
  auto place = [&](std::size_t i, double sign) {
    const glm::dvec2 q = mid + flat.points[i] * size;
    const double z = sign * depth * std::sqrt(u[i]) * size;
    return glm::vec3(float(q.x), float(q.y), float(z));
  };
  for (std::size_t i = 0; i < rim; ++i) mesh.vertices.push_back(place(i, 0));
  for (std::size_t i = rim; i < n; ++i) mesh.vertices.push_back(place(i, -1));
  for (std::size_t i = rim; i < n; ++i) mesh.vertices.push_back(place(i, 1));
  auto front = [&](std::uint32_t i) { return i; };
  auto back = [&](std::uint32_t i) { return i < rim ? i : std::uint32_t(i + (n - rim)); };
  for (const Tri& t : flat.triangles) {
    // Delaunay gives counter-clockwise in (x, y): its normal is +z, the back sheet's outside.
    mesh.triangles.push_back({front(t[0]), front(t[2]), front(t[1])});
    mesh.triangles.push_back({back(t[0]), back(t[1]), back(t[2])});
  }
  return mesh;
}

}  // namespace ink
