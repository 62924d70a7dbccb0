#include "core/rig/chain_moves.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace ink {

namespace {

glm::dvec3 unitOr(const glm::dvec3& v, const glm::dvec3& otherwise) {
  const double l = glm::length(v);
  return l > 1e-12 ? v / l : otherwise;
}

// The part of v across `axis` (a unit vector).
glm::dvec3 across(const glm::dvec3& v, const glm::dvec3& axis) { return v - axis * glm::dot(v, axis); }

// Which way the joint goes across the line to the target: towards the pole; else the joint's
// side of the line to the end now; else up the picture plane (or, for a line straight into
// the picture, up the screen).
glm::dvec3 bendDirection(const glm::dvec3& towards, const glm::dvec3& toPole, const glm::dvec3& toJoint,
                         const glm::dvec3& toEnd, double scale) {
  const glm::dvec3 bentNow = across(toJoint, unitOr(toEnd, towards));
  for (const glm::dvec3& v : {toPole, bentNow}) {
    const glm::dvec3 a = across(v, towards);
    if (glm::length(a) > 1e-9 * std::max(scale, 1.0)) return glm::normalize(a);
  }
  const glm::dvec3 up = glm::cross(towards, glm::dvec3{0, 0, 1});
  return glm::length(up) > 1e-9 ? glm::normalize(up) : glm::dvec3{0, -1, 0};
}

glm::dvec3 segmentOf(const ChainPose& frames, std::size_t k) {
  return (k + 1 < frames.size() ? frames.head(k + 1) : frames.end()) - frames.head(k);
}

void turnSegment(ChainPose& frames, std::size_t k, const glm::dvec3& from, const glm::dvec3& to,
                 const glm::dvec3& fallbackAxis) {
  frames.setPose(k, frames.poseFor(k, swingBetween(from, to, fallbackAxis) * frames.world(k)));
}

}  // namespace

void turnEndTowards(ChainPose& frames, std::size_t k, const glm::dvec3& target) {
  const glm::dvec3 pivot = frames.head(k);
  turnSegment(frames, k, frames.end() - pivot, target - pivot, {0, 0, 1});
}

void bendLimbTowards(ChainPose& frames, std::size_t k, const glm::dvec3& target, const glm::dvec3& pole) {
  const glm::dvec3 shoulder = frames.head(k), elbow = frames.head(k + 1), hand = frames.end();
  const double upper = glm::length(elbow - shoulder), lower = frames.bone(k + 1).length;
  const glm::dvec3 toTarget = target - shoulder;
  const double d = glm::length(toTarget);
  const glm::dvec3 towards = unitOr(toTarget, unitOr(hand - shoulder, unitOr(elbow - shoulder, {1, 0, 0})));
  const glm::dvec3 bend = bendDirection(towards, pole - shoulder, elbow - shoulder, hand - shoulder, upper + lower);
  const glm::dvec3 planeNormal = glm::cross(towards, bend);
  if (upper > 0) {
    // The law of cosines puts the elbow along the line to the target; clamped, the limb is
    // straight beyond reach and folded too close.
    const double c = d > 0 ? std::clamp((upper * upper + d * d - lower * lower) / (2 * upper * d), -1.0, 1.0) : -1.0;
    const double s = std::sqrt(std::max(0.0, 1 - c * c));
    turnSegment(frames, k, elbow - shoulder, upper * (c * towards + s * bend), planeNormal);
  }
  // The forearm points at the target from where the elbow went (held back by its limits,
  // perhaps): on it when reachable, straight out beyond it, folded back short of it.
  turnSegment(frames, k + 1, frames.end() - frames.head(k + 1), unitOr(target - frames.head(k + 1), towards),
              planeNormal);
}

void reachPass(ChainPose& frames, const glm::dvec3& target, ChainScratch& scratch) {
  const std::size_t m = frames.size();
  std::vector<glm::dvec3>& p = scratch.points;
  p.resize(m + 1);
  for (std::size_t k = 0; k < m; ++k) p[k] = frames.head(k);
  p[m] = frames.end();
  const glm::dvec3 root = p[0];
  // Backward from the end on the target, then forward from the root in its place; each
  // segment keeps its length and lies on the line from its fixed end to its free end's old place.
  p[m] = target;
  for (std::size_t k = m; k-- > 0;) {
    const double length = glm::length(segmentOf(frames, k));
    p[k] = p[k + 1] + length * unitOr(p[k] - p[k + 1], unitOr(segmentOf(frames, k), {1, 0, 0}) * -1.0);
  }
  p[0] = root;
  for (std::size_t k = 0; k < m; ++k) {
    const double length = glm::length(segmentOf(frames, k));
    p[k + 1] = p[k] + length * unitOr(p[k + 1] - p[k], unitOr(segmentOf(frames, k), {1, 0, 0}));
  }
  for (std::size_t k = 0; k < m; ++k) turnSegment(frames, k, segmentOf(frames, k), p[k + 1] - frames.head(k), {0, 0, 1});
}

void leastSquaresStep(ChainPose& frames, const glm::dvec3& target, ChainScratch& scratch) {
  const std::size_t m = frames.size();
  const glm::dvec3 error = target - frames.end();
  // With every joint free about the three model axes, J J^T = sum over joints of
  // (|r|^2 I - r r^T), r from the joint's head to the end; joint k turns by r_k x y where
  // (J J^T + damping I) y = error.
  glm::dmat3 jjt(0.0);
  double scale = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const glm::dvec3 r = frames.end() - frames.head(k);
    jjt += glm::dmat3(glm::dot(r, r)) - glm::outerProduct(r, r);
    scale += glm::dot(r, r);
  }
  const double damping = 1e-6 * scale + glm::dot(error, error);
  const glm::dvec3 y = glm::inverse(jjt + glm::dmat3(damping)) * error;
  std::vector<glm::dvec3>& turns = scratch.points;
  std::vector<glm::dquat>& before = scratch.rotations;
  turns.resize(m);
  before.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    turns[k] = glm::cross(frames.end() - frames.head(k), y);
    before[k] = frames.world(k);
  }
  // The turns are about the axes as they were; each joint's turn rides on its parents'
  // turns, so its new rotation is (the turns so far, root first) * its old one.
  glm::dquat carried{1, 0, 0, 0};
  for (std::size_t k = 0; k < m; ++k) {
    const double angle = glm::length(turns[k]);
    if (angle > 0) carried = carried * glm::angleAxis(angle, turns[k] / angle);
    frames.setPose(k, frames.poseFor(k, carried * before[k]));
  }
}

double reachOf(const ChainPose& frames) {
  double reach = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) reach += glm::length(segmentOf(frames, k));
  return reach;
}

void straightenTowards(ChainPose& frames, const glm::dvec3& target) {
  for (std::size_t k = 0; k < frames.size(); ++k)
    turnSegment(frames, k, segmentOf(frames, k), target - frames.head(k), {0, 0, 1});
}

}  // namespace ink
