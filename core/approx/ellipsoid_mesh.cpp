#include "core/approx/ellipsoid_mesh.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace ink {

ApproxMesh ellipsoidMesh(const EllipseFit& e, double depth, std::size_t detail) {
  // n bands of latitude (n even, so the rim is ring n / 2) and m = 2n points a ring: 4n^2
  // triangles, less the poles' halves.
  const std::size_t n = std::max<std::size_t>(4, 2 * std::size_t(std::round(std::sqrt(double(detail) / 4) / 2)));
  const std::size_t m = 2 * n;
  const double c = std::cos(e.angle), s = std::sin(e.angle);
  auto toModel = [&](double x, double y, double z) {
    return glm::vec3(float(e.centre.x + c * x - s * y), float(e.centre.y + s * x + c * y), float(z));
  };
  auto normalAt = [&](double x, double y, double z) {
    const glm::dvec3 g{x / (e.a * e.a), y / (e.b * e.b), z / (depth * depth)};
    return glm::vec3(glm::normalize(glm::dvec3{c * g.x - s * g.y, s * g.x + c * g.y, g.z}));
  };
  ApproxMesh mesh;
  auto add = [&](double x, double y, double z) {
    mesh.vertices.push_back(toModel(x, y, z));
    mesh.normals.push_back(normalAt(x, y, z));
  };
  add(0, 0, -depth);  // the front pole, facing the viewer
  for (std::size_t k = 1; k < n; ++k) {
    const double phi = M_PI * double(k) / double(n);
    const double r = std::sin(phi), z = k == n / 2 ? 0.0 : -std::cos(phi);
    for (std::size_t j = 0; j < m; ++j) {
      const double theta = 2 * M_PI * double(j) / double(m);
      add(e.a * r * std::cos(theta), e.b * r * std::sin(theta), depth * z);
    }
  }
  add(0, 0, depth);
  const std::uint32_t last = std::uint32_t(mesh.vertices.size() - 1);
  auto ring = [&](std::size_t k, std::size_t j) { return std::uint32_t(1 + (k - 1) * m + j % m); };
  for (std::size_t j = 0; j < m; ++j) mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (std::size_t k = 1; k + 1 < n; ++k)
    for (std::size_t j = 0; j < m; ++j) {
      mesh.triangles.push_back({ring(k, j), ring(k + 1, j), ring(k + 1, j + 1)});
      mesh.triangles.push_back({ring(k, j), ring(k + 1, j + 1), ring(k, j + 1)});
    }
  for (std::size_t j = 0; j < m; ++j) mesh.triangles.push_back({last, ring(n - 1, j + 1), ring(n - 1, j)});
  // Each triangle turned to face outward, as its corners' surface normals do.
  for (auto& t : mesh.triangles) {
    const glm::vec3 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], d = mesh.vertices[t[2]];
    const glm::vec3 face = glm::cross(b - a, d - a);
    if (glm::dot(face, mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]]) < 0) std::swap(t[1], t[2]);
  }
  mesh.ellipsoid = true;
  return mesh;
}

}  // namespace ink
