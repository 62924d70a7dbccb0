#pragma once
// The moves the IK solvers make on a chain's frames: one joint turning the end towards the
// target (a step of cyclic coordinate descent), the last two joints bending analytically as a
// limb, the chain straightening at a target out of reach. Each respects the joints' limits
// (ChainPose::setPose clamps).
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "core/rig/chain_pose.hpp"

namespace ink {

/// Joint k turns (the shortest way) so that the chain's end points at `target`.
void turnEndTowards(ChainPose& frames, std::size_t k, const glm::dvec3& target);

/// Joints k and k + 1, the last two, as a limb: the end on the target when the pair can reach
/// it, bending in the plane of (joint k's head, target, pole) with joint k + 1 on the pole's
/// side. A pole on the line to the target (or at joint k's head) keeps the bend the pair has
/// now; a straight pair bends up the picture plane. Out of reach: straight at the target; too
/// close: folded as far as it goes.
void bendLimbTowards(ChainPose& frames, std::size_t k, const glm::dvec3& target, const glm::dvec3& pole);

/// Buffers the passes below work in: sized on first use, reused after (no allocation per pass).
struct ChainScratch {
  std::vector<glm::dvec3> points;
  std::vector<glm::dquat> rotations;
};

/// One forward-and-backward reaching pass (FABRIK) over the joint positions, turned into
/// joint rotations root first (each segment points at its joint's new place).
void reachPass(ChainPose& frames, const glm::dvec3& target, ChainScratch& scratch);

/// One damped least-squares step (every joint turns a little about its head at once, the
/// turns that best move the end onto the target to first order). Converges where descent
/// and reaching crawl: near full extension. Damped by the error, so far off it steps carefully.
void leastSquaresStep(ChainPose& frames, const glm::dvec3& target, ChainScratch& scratch);

/// Longest distance the chain's end can get from its root's head: the sum of its segments
/// (head to next head, the last bone to its tail), which no pose changes.
double reachOf(const ChainPose& frames);

/// Root first, every segment points at the target: the chain ends straight, exactly.
void straightenTowards(ChainPose& frames, const glm::dvec3& target);

}  // namespace ink
