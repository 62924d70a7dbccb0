#include "core/rig/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/rig/chain_moves.hpp"
#include "core/rig/chain_pose.hpp"

namespace ink {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Refusal refused() { return refuse("the chain is not a run of bones from parent to child, or the target is not a point"); }

// Solvers see the pose sized to the bones (missing entries are the rest).
bool prepare(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain, const glm::dvec3& target,
             ChainPose& frames) {
  if (!finite(target)) return false;
  if (pose.size() < skeleton.bones.size()) pose.resize(skeleton.bones.size(), glm::dquat{1, 0, 0, 0});
  return frames.reset(skeleton, pose, chain);
}

bool anyLimits(const ChainPose& frames) {
  for (std::size_t k = 0; k < frames.size(); ++k)
    if (frames.bone(k).limits.on) return true;
  return false;
}

IkReach finish(const ChainPose& frames, std::vector<glm::dquat>& pose, int iterations, const glm::dvec3& target,
                double tolerance) {
  frames.writeTo(pose);
  const double distance = glm::length(target - frames.end());
  return {distance <= tolerance, distance, iterations};
}

}  // namespace

IkChain chainEndingAt(const Skeleton& skeleton, std::size_t endBone, std::size_t count) {
  IkChain chain;
  const std::size_t n = skeleton.bones.size();
  for (std::size_t i = endBone; i < n && chain.size() < count;) {
    chain.push_back(i);
    const std::string& parentId = skeleton.bones[i].parentId;
    const std::size_t p = parentId.empty() ? kNoBone : skeleton.boneIndex(parentId);
    if (p >= i) break;  // a root (or a parent listed after its child, which FK treats as none)
    i = p;
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

Result<IkReach> solveTwoBone(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain,
                      const glm::dvec3& target, const glm::dvec3& pole, double tolerance) {
  ChainPose frames;
  if (chain.size() != 2 || !finite(pole) || !prepare(skeleton, pose, chain, target, frames)) return refused();
  bendLimbTowards(frames, 0, target, pole);
  return finish(frames, pose, 1, target, tolerance);
}

Result<IkReach> solveChain(const Skeleton& skeleton, std::vector<glm::dquat>& pose, const IkChain& chain,
                    const glm::dvec3& target, int maxIterations, double tolerance) {
  ChainPose frames;
  if (!prepare(skeleton, pose, chain, target, frames)) return refused();
  const auto far = [&] { return glm::length(target - frames.end()) > tolerance; };
  if (!far() || maxIterations <= 0) return finish(frames, pose, 0, target, tolerance);
  const std::size_t m = frames.size();
  if (glm::length(target - frames.head(0)) >= reachOf(frames)) {
    // Out of reach the chain points straight at it; descent would only approach that.
    straightenTowards(frames, target);
    if (!anyLimits(frames)) return finish(frames, pose, 1, target, tolerance);
  }
  int sweeps = 0;
  ChainScratch scratch;
  while (sweeps < maxIterations && far()) {
    ++sweeps;
    // Descent from the end towards the root (a two-bone chain bends as a limb, keeping the way
    // it bends: exact in one step). Descent crawls when the chain is nearly straight, so a
    // sweep that leaves the end short goes on with a reaching pass, which bends and straightens
    // the whole chain at once, and a least-squares step, which closes the last gap near full
    // extension: together a few sweeps where descent alone took hundreds.
    if (m == 2) bendLimbTowards(frames, 0, target, frames.head(0));
    else
      for (std::size_t k = m; k-- > 0 && far();) turnEndTowards(frames, k, target);
    if (far()) reachPass(frames, target, scratch);
    if (far()) leastSquaresStep(frames, target, scratch);
  }
  return finish(frames, pose, sweeps, target, tolerance);
}

}  // namespace ink
