#include "core/rig/inverse_kinematics.hpp"

// Placeholder so everything links; the solvers are being written.
namespace ink {

IkChain chainEndingAt(const Skeleton&, std::size_t, std::size_t) { return {}; }

IkResult solveTwoBone(const Skeleton&, std::vector<glm::dquat>&, const IkChain&, const glm::dvec3&,
                      const glm::dvec3&, double) {
  return {};
}

IkResult solveChain(const Skeleton&, std::vector<glm::dquat>&, const IkChain&, const glm::dvec3&, int, double) {
  return {};
}

}  // namespace ink
