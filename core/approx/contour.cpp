#include "core/approx/contour.hpp"

#include <algorithm>

#include <glm/geometric.hpp>

namespace ink {

namespace {

struct Walker {
  const ApproxMesh& mesh;
  const ObjectToView& place;
  const std::vector<std::array<std::uint32_t, 3>>& nb;
  std::vector<double> g;        // per vertex: the view normal's z (unit)
  std::vector<char> visited;    // per triangle

  bool away(std::uint32_t v) const { return g[v] >= 0; }
  bool crosses(std::uint32_t t, int e) const {
    const auto& tri = mesh.triangles[t];
    return away(tri[e]) != away(tri[(e + 1) % 3]);
  }
  bool crossing(std::uint32_t t) const {
    return crosses(t, 0) || crosses(t, 1) || crosses(t, 2);
  }
  ContourPoint pointOn(std::uint32_t t, int e) const {
    const std::uint32_t a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
    const double s = std::clamp(g[a] / (g[a] - g[b]), 0.0, 1.0);
    ContourPoint p;
    p.object = glm::mix(glm::dvec3(mesh.vertices[a]), glm::dvec3(mesh.vertices[b]), s);
    p.view = place.point(p.object);
    const glm::dvec3 n = glm::mix(glm::dvec3(mesh.normals[a]), glm::dvec3(mesh.normals[b]), s);
    const double len = glm::length(n);
    p.normal = len > 0 ? n / len : glm::dvec3(0, 0, -1);
    p.triangle = t;
    return p;
  }
  // From triangle t leaving through edge e: the triangle entered and its entry edge.
  bool across(std::uint32_t t, int e, std::uint32_t& next, int& entry) const {
    next = nb[t][e];
    if (next == kNoNeighbour) return false;
    const std::uint32_t a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
    for (int k = 0; k < 3; ++k)
      if (mesh.triangles[next][k] == b && mesh.triangles[next][(k + 1) % 3] == a) {
        entry = k;
        return true;
      }
    return false;
  }
  int otherCrossing(std::uint32_t t, int entry) const {
    for (int e = 0; e < 3; ++e)
      if (e != entry && crosses(t, e)) return e;
    return -1;
  }
  // Follows the contour from triangle t out of edge e until it closes or runs off an edge.
  bool follow(std::uint32_t start, std::uint32_t t, int e, std::vector<ContourPoint>& out) {
    for (;;) {
      out.push_back(pointOn(t, e));
      std::uint32_t next;
      int entry;
      if (!across(t, e, next, entry)) return false;
      if (next == start) return true;
      if (visited[next]) return false;
      visited[next] = 1;
      const int exit = otherCrossing(next, entry);
      if (exit < 0) return false;
      t = next;
      e = exit;
    }
  }
};

}  // namespace

std::vector<ContourLoop> contourLoops(const ApproxMesh& mesh, const ObjectToView& place) {
  std::vector<ContourLoop> loops;
  if (mesh.normals.size() != mesh.vertices.size()) return loops;
  std::vector<std::array<std::uint32_t, 3>> local;
  if (mesh.neighbours.size() != mesh.triangles.size()) local = neighboursOf(mesh.triangles);
  Walker w{mesh, place, local.empty() ? mesh.neighbours : local, {}, {}};
  w.g.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::dvec3 n = place.normals * glm::dvec3(mesh.normals[i]);
    const double len = glm::length(n);
    w.g[i] = len > 0 ? n.z / len : 0;
  }
  w.visited.assign(mesh.triangles.size(), 0);
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    if (w.visited[t] || !w.crossing(t)) continue;
    w.visited[t] = 1;
    int first = -1, second = -1;
    for (int e = 0; e < 3; ++e)
      if (w.crosses(t, e)) (first < 0 ? first : second) = e;
    if (second < 0) continue;  // a sign change needs two crossing edges
    ContourLoop loop;
    loop.closed = w.follow(t, t, first, loop.points);
    if (!loop.closed) {
      // Ran off an open edge: walk the other way from the start and put that part first.
      std::vector<ContourPoint> before;
      w.follow(t, t, second, before);
      std::reverse(before.begin(), before.end());
      before.insert(before.end(), loop.points.begin(), loop.points.end());
      loop.points = std::move(before);
    }
    if (loop.points.size() >= 2) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace ink
