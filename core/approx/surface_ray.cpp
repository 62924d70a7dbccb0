// castRay: the view ray through a point turned into each object's space (where the mesh and
// its box tree live), nearest hit over the objects. nearestRim: the nearest point of each
// object's contour as seen (contour.hpp).
#include "core/approx/surface_ray.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/approx/contour.hpp"

namespace ink {

namespace {

struct RayHit {
  double t = INFINITY;
  std::uint32_t triangle = 0;
  double u = 0, v = 0;  // barycentric weights of corners 1 and 2
};

// Moller-Trumbore, either side of the triangle.
void intersect(const ApproxMesh& mesh, std::uint32_t tri, const glm::dvec3& o, const glm::dvec3& d, RayHit& best) {
  const auto& t = mesh.triangles[tri];
  const glm::dvec3 a = mesh.vertices[t[0]], e1 = glm::dvec3(mesh.vertices[t[1]]) - a,
                   e2 = glm::dvec3(mesh.vertices[t[2]]) - a;
  const glm::dvec3 p = glm::cross(d, e2);
  const double det = glm::dot(e1, p);
  if (!(std::abs(det) > 0)) return;
  const glm::dvec3 s = o - a;
  const double u = glm::dot(s, p) / det;
  if (u < -1e-9 || u > 1 + 1e-9) return;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(d, q) / det;
  if (v < -1e-9 || u + v > 1 + 1e-9) return;
  const double dist = glm::dot(e2, q) / det;
  if (dist < best.t) best = {dist, tri, u, v};
}

bool invertible(const ObjectToView& place, glm::dmat3& inverse) {
  if (!usable(place)) return false;
  inverse = glm::inverse(place.linear);
  return true;
}

bool considered(const std::vector<PosedObject>& objects, std::uint32_t i, std::optional<std::uint32_t> only) {
  return (!only || *only == i) && objects[i].mesh && !objects[i].mesh->triangles.empty() &&
         objects[i].mesh->normals.size() == objects[i].mesh->vertices.size();
}

}  // namespace

std::optional<SurfaceHit> castRay(const std::vector<PosedObject>& objects, glm::dvec2 point,
                                  std::optional<std::uint32_t> only) {
  if (!std::isfinite(point.x) || !std::isfinite(point.y)) return std::nullopt;
  std::optional<SurfaceHit> nearest;
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    if (!considered(objects, i, only)) continue;
    const ApproxMesh& mesh = *objects[i].mesh;
    glm::dmat3 inv;
    if (!invertible(objects[i].place, inv)) continue;
    // View point (x, y, t) is object point o + t d: the ray's parameter is the view depth.
    const glm::dvec3 o = inv * (glm::dvec3(point, 0.0) - objects[i].place.offset);
    const glm::dvec3 d = inv * glm::dvec3(0, 0, 1);
    RayHit best;
    if (mesh.tree.triangles == mesh.triangles.size()) {
      mesh.tree.forEachNear(o, d, -INFINITY, INFINITY, [&](std::uint32_t t) { intersect(mesh, t, o, d, best); });
    } else {
      for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) intersect(mesh, t, o, d, best);
    }
    if (!std::isfinite(best.t) || (nearest && nearest->depth <= best.t)) continue;
    const auto& tri = mesh.triangles[best.triangle];
    const double w = 1 - best.u - best.v;
    const glm::dvec3 n = w * glm::dvec3(mesh.normals[tri[0]]) + best.u * glm::dvec3(mesh.normals[tri[1]]) +
                         best.v * glm::dvec3(mesh.normals[tri[2]]);
    const double len = glm::length(n);
    nearest = SurfaceHit{i, best.t, o + best.t * d, len > 0 ? n / len : glm::dvec3(0, 0, -1)};
  }
  return nearest;
}

std::optional<SurfaceHit> nearestRim(const std::vector<PosedObject>& objects, glm::dvec2 point,
                                     std::optional<std::uint32_t> only) {
  if (!std::isfinite(point.x) || !std::isfinite(point.y)) return std::nullopt;
  std::optional<SurfaceHit> nearest;
  double best = INFINITY;
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    if (!considered(objects, i, only)) continue;
    glm::dmat3 inv;
    if (!invertible(objects[i].place, inv)) continue;
    for (const ContourLoop& loop : contourLoops(*objects[i].mesh, objects[i].place)) {
      const std::size_t n = loop.points.size(), edges = loop.closed ? n : n - 1;
      for (std::size_t k = 0; k < edges; ++k) {
        const ContourPoint& a = loop.points[k];
        const ContourPoint& b = loop.points[(k + 1) % n];
        const glm::dvec2 pa{a.view}, ab = glm::dvec2(b.view) - pa;
        const double len2 = glm::dot(ab, ab);
        const double s = len2 > 0 ? std::clamp(glm::dot(point - pa, ab) / len2, 0.0, 1.0) : 0.0;
        const glm::dvec2 q = pa + s * ab;
        const double dist = glm::length(point - q);
        if (!(dist < best)) continue;
        best = dist;
        // The miss's offset in the picture, carried in object space so it follows the object.
        const glm::dvec3 rim = glm::mix(a.object, b.object, s);
        const glm::dvec3 blend = glm::mix(a.normal, b.normal, s);
        const glm::dvec3 normal = glm::length(blend) > 0 ? glm::normalize(blend) : a.normal;
        nearest = SurfaceHit{i, glm::mix(a.view.z, b.view.z, s), rim + inv * glm::dvec3(point - q, 0.0), normal};
      }
    }
  }
  return nearest;
}

}  // namespace ink
