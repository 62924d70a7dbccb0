// buildApproxObject: the checked outline, then an ellipsoid or an inflation, then the lookups
// rays and silhouettes use.
#include "core/approx/approx_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "core/approx/ellipsoid_mesh.hpp"
#include "core/approx/inflation.hpp"
#include "core/approx/outline.hpp"

namespace ink {

namespace {

// The triangulation is quadratic in the worst case: beyond this a build would take seconds.
constexpr std::size_t kMinDetail = 64, kMaxDetail = 20'000;

// Area-weighted face normals summed at the corners: the rim, shared by both sheets, then
// faces outward in the drawing plane, as a silhouette's normal should.
void smoothNormals(ApproxMesh& mesh) {
  std::vector<glm::dvec3> sum(mesh.vertices.size(), glm::dvec3(0));
  for (const auto& t : mesh.triangles) {
    const glm::dvec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const glm::dvec3 face = glm::cross(b - a, c - a);
    for (std::uint32_t k : t) sum[k] += face;
  }
  mesh.normals.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    mesh.normals[i] = len > 0 ? glm::vec3(sum[i] / len) : glm::vec3(0, 0, -1);
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 3>> neighboursOf(const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const std::size_t n = triangles.size();
  std::vector<std::array<std::uint32_t, 3>> neighbours(n, {kNoNeighbour, kNoNeighbour, kNoNeighbour});
  std::unordered_map<std::uint64_t, std::uint32_t> open;  // directed edge -> (triangle, edge)
  open.reserve(n * 3);
  auto key = [](std::uint32_t a, std::uint32_t b) { return std::uint64_t(a) << 32 | b; };
  for (std::uint32_t t = 0; t < n; ++t)
    for (std::uint32_t e = 0; e < 3; ++e) {
      const std::uint32_t a = triangles[t][e], b = triangles[t][(e + 1) % 3];
      auto twin = open.find(key(b, a));
      if (twin != open.end()) {
        const std::uint32_t other = twin->second / 3, oe = twin->second % 3;
        neighbours[t][e] = other;
        neighbours[other][oe] = t;
        open.erase(twin);
      } else {
        open[key(a, b)] = t * 3 + e;
      }
    }
  return neighbours;
}

void indexMesh(ApproxMesh& mesh) {
  mesh.neighbours = neighboursOf(mesh.triangles);
  mesh.tree.build(mesh.vertices, mesh.triangles);
}

Result<ApproxMesh> buildApproxObject(const ApproxObject& object, std::size_t detail) {
  if (!(object.depth >= 0.05 && object.depth <= 4))
    return refuse("an object's depth is between 0.05 and 4 (1 is as deep as it is wide)");
  auto outline = outlineOf(object.source);
  if (!outline) return outline.refusal();
  detail = std::clamp(detail, kMinDetail, kMaxDetail);
  const std::vector<glm::dvec2>& poly = outline.value();
  const EllipseFit fit = fitEllipse(poly);
  const bool ellipse = object.shape == ApproxShape::Ellipsoid ||
                       (object.shape == ApproxShape::Auto && fit.ok && fit.error < kEllipseTolerance);
  ApproxMesh mesh;
  if (ellipse) {
    if (!fit.ok) return refuse("no ellipse fits this outline: draw a rounder form");
    mesh = ellipsoidMesh(fit, fit.b * object.depth, detail);
  } else {
    auto inflated = inflateOutline(poly, object.depth, detail);
    if (!inflated) return inflated.refusal();
    mesh = std::move(inflated.value());
    smoothNormals(mesh);
  }
  glm::dvec2 lo = poly[0], hi = poly[0];
  for (glm::dvec2 p : poly) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  mesh.centre = glm::vec3(float((lo.x + hi.x) / 2), float((lo.y + hi.y) / 2), 0.0f);
  indexMesh(mesh);
  return mesh;
}

}  // namespace ink
