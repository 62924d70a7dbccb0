#include "core/tree/tree_wind.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "core/tree/tree_random.hpp"

namespace ink {

namespace {

constexpr std::uint64_t kWindStream = 0x57494E44535741ull;
constexpr double kTwoPi = 6.283185307179586;

// The rotation by |r| radians about r (Rodrigues); the identity for r = 0.
glm::dmat3 rotationAbout(const glm::dvec3& r) {
  const double angle = glm::length(r);
  if (!(angle > 0)) return glm::dmat3(1.0);
  const glm::dvec3 k = r / angle;
  const double c = std::cos(angle), s = std::sin(angle), t = 1 - c;
  // Columns: where the axes go.
  return glm::dmat3(t * k.x * k.x + c, t * k.x * k.y + s * k.z, t * k.x * k.z - s * k.y,
                    t * k.x * k.y - s * k.z, t * k.y * k.y + c, t * k.y * k.z + s * k.x,
                    t * k.x * k.z + s * k.y, t * k.y * k.z - s * k.x, t * k.z * k.z + c);
}

}  // namespace

double gustSignal(const TreeWind& wind, std::uint64_t seed, std::size_t branch, double seconds) {
  TreeRandom r = randomAt(seed ^ kWindStream, branch);
  // The first sine nearly in phase over the tree (it sways as one), the second the branch's own.
  const double a = 0.6 * kTwoPi * r.uniform(), b = kTwoPi * r.uniform();
  const double gusts = std::isfinite(wind.gusts) && wind.gusts > 0 ? wind.gusts : 0;
  const double t = std::isfinite(seconds) ? seconds : 0;
  const double w = kTwoPi * gusts;
  return 0.6 + 0.25 * std::sin(w * t + a) + 0.15 * std::sin(2.3 * w * t + b);
}

bool windBlows(const TreeWind& wind) { return std::isfinite(wind.strength) && wind.strength != 0; }

void swayTree(const TreeSkeleton& rest, const TreeWind& wind, std::uint64_t seed, double seconds,
              const glm::dmat3& treeToScene, TreeSkeleton& out) {
  out.branches.resize(rest.branches.size());
  std::copy(rest.branches.begin(), rest.branches.end(), out.branches.begin());
  if (!windBlows(wind) || rest.branches.empty()) return;
  const double d = glm::radians(std::isfinite(wind.direction) ? wind.direction : 0.0);
  const glm::dvec3 blow = glm::transpose(treeToScene) * glm::dvec3(std::cos(d), 0, std::sin(d));

  const std::size_t n = rest.branches.size();
  thread_local std::vector<double> pathEnd;
  thread_local std::vector<glm::dmat3> turned;  // each branch's accumulated sway, tree frame
  pathEnd.resize(n);
  turned.resize(n);
  double longest = 0;
  int highest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Branch& b = rest.branches[i];
    const double start = b.parent >= 0 ? pathEnd[std::size_t(b.parent)] : 0;
    pathEnd[i] = start + std::max(b.length, 0.0);
    longest = std::max(longest, pathEnd[i]);
    highest = std::max(highest, b.order);
  }
  if (!(longest > 0) || !std::isfinite(longest)) return;
  const double strength = glm::radians(wind.strength);
  for (std::size_t i = 0; i < n; ++i) {
    const Branch& b = rest.branches[i];
    Branch& o = out.branches[i];
    const bool child = b.parent >= 0;
    const std::size_t p = child ? std::size_t(b.parent) : 0;
    const double s = child ? pathEnd[p] / longest : 0, e = pathEnd[i] / longest;
    const double flexibility = highest > 0 ? 0.5 + 0.5 * double(b.order) / double(highest) : 1.0;
    const double angle = strength * flexibility * (e * e - s * s) * gustSignal(wind, seed, i, seconds);
    const glm::dvec3 heading = b.world[0];
    const glm::dmat3 sway = rotationAbout(angle * glm::cross(heading, blow));
    const glm::dmat3 carried = child ? turned[p] : glm::dmat3(1.0);
    turned[i] = sway * carried;
    const Branch& parentRest = child ? rest.branches[p] : b;
    o.base = child ? out.branches[p].tip + carried * (b.base - parentRest.tip) : b.base;
    o.tip = o.base + turned[i] * (b.tip - b.base);
    o.world = turned[i] * b.world;
  }
}

}  // namespace ink
