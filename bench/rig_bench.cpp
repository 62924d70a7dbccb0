// Level-2 IK budget: a 4-bone chain solve <= 20 us natively (a drag re-solves every pointer
// move). An arm of four bones (upper arm, forearm, hand, finger) hanging from a posed two-bone
// body, from a fixed bent start pose to a reachable target; and the analytic two-bone limb.
#include <random>

#include "bench/harness.hpp"
#include "core/rig/bone_rotation.hpp"
#include "core/rig/forward_kinematics.hpp"
#include "core/rig/inverse_kinematics.hpp"

namespace {

using namespace ink;

Skeleton bodyWithArm() {
  Skeleton s;
  const double lengths[] = {60, 50, 45, 40, 20, 12};
  const char* names[] = {"hips", "chest", "upper arm", "forearm", "hand", "finger"};
  for (int i = 0; i < 6; ++i) {
    Bone b;
    b.id = "b" + std::to_string(i + 1);
    b.name = names[i];
    b.parentId = i == 0 ? "" : s.bones.back().id;
    b.head = i == 0 ? glm::dvec3{400, 300, 0} : glm::dvec3{s.bones.back().length, 0, 0};
    b.rest = rotationFromAngles(0, 0, i == 0 ? -90 : i == 2 ? 120 : 10);
    b.length = lengths[i];
    s.bones.push_back(b);
  }
  return s;
}

std::vector<glm::dquat> startPose() {
  return {rotationFromAngles(10, 0, 5), rotationFromAngles(0, 10, -5), rotationFromAngles(20, 10, 30),
          rotationFromAngles(-10, 0, 40), rotationFromAngles(0, 0, 15), rotationFromAngles(0, 0, 10)};
}

// Where a pose of the arm puts the fingertip: a target the chain can reach.
glm::dvec3 reachable(const Skeleton& s, std::vector<glm::dquat> pose, const BonePose* arm) {
  for (int i = 0; i < 4; ++i) pose[2 + i] = rotationFromAngles(arm[i].yaw, arm[i].pitch, arm[i].roll);
  std::vector<BoneFrame> frames;
  boneFrames(s, pose, frames);
  return frames.back().tail;
}

// Solves per timed run: single solves are well under the clock's resolution.
constexpr int kBatch = 200;

template <typename Solve>
void measure(std::vector<bench::Figure>& out, const std::string& name, const std::string& note, Solve solve) {
  auto runs = bench::timeRuns([&] { for (int k = 0; k < kBatch; ++k) solve(); }, 300, 10);
  for (double& r : runs) r /= kBatch;
  out.push_back({name, bench::median(runs), "us", note + ", median of batches of " + std::to_string(kBatch)});
  out.push_back({name + "_max_batch", bench::maxOf(runs), "us", "slowest batch of the same, per solve"});
}

static bench::Register chain("rig/ik_4_bone_chain", [](std::vector<bench::Figure>& out) {
  const Skeleton s = bodyWithArm();
  const std::vector<glm::dquat> start = startPose();
  // Nearly straight out: the slow case for descent alone.
  const BonePose armPose[4] = {{"", 30, -20, -60}, {"", 5, 3, -5}, {"", -4, 0, 6}, {"", 0, 5, 3}};
  const glm::dvec3 target = reachable(s, start, armPose);
  const IkChain arm = chainEndingAt(s, 5, 4);
  std::vector<glm::dquat> pose = start;
  IkReach r;
  measure(out, "rig.ik_4_bone_chain", "solveChain of a 4-bone arm on a posed body, fixed start pose to a reachable target", [&] {
    pose.assign(start.begin(), start.end());
    r = solveChain(s, pose, arm, target).valueOr(IkReach{});
  });
  out.push_back({"rig.ik_4_bone_chain_sweeps", double(r.iterations), "count",
                 std::string("sweeps of that solve (") + (r.reached ? "reached" : "NOT reached") + ")"});

  // The same chain to 500 random reachable targets: the mean and the slowest.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(-90, 90);
  std::vector<glm::dvec3> targets;
  for (int k = 0; k < 500; ++k) {
    BonePose p[4];
    for (BonePose& b : p) b = {"", angle(rng), angle(rng) / 2, angle(rng)};
    targets.push_back(reachable(s, start, p));
  }
  int missed = 0, maxSweeps = 0;
  glm::dvec3 hardest = targets[0];
  const double t0 = bench::nowMicros();
  for (const glm::dvec3& t : targets) {
    pose.assign(start.begin(), start.end());
    r = solveChain(s, pose, arm, t).valueOr(IkReach{});
    missed += r.reached ? 0 : 1;
    if (r.iterations > maxSweeps) maxSweeps = r.iterations, hardest = t;
  }
  out.push_back({"rig.ik_4_bone_chain_random_mean", (bench::nowMicros() - t0) / double(targets.size()), "us",
                 "the same chain from the same start to 500 random reachable targets, mean (" + std::to_string(missed) +
                     " not reached in 32 sweeps)"});
  measure(out, "rig.ik_4_bone_chain_hardest", "the one of those targets taking most sweeps (" + std::to_string(maxSweeps) + ")", [&] {
    pose.assign(start.begin(), start.end());
    r = solveChain(s, pose, arm, hardest).valueOr(IkReach{});
  });
});

static bench::Register twoBone("rig/ik_two_bone", [](std::vector<bench::Figure>& out) {
  const Skeleton s = bodyWithArm();
  const std::vector<glm::dquat> start = startPose();
  const BonePose armPose[4] = {{"", 30, -10, -40}, {"", 0, 20, 70}, {}, {}};
  const glm::dvec3 target = reachable(s, start, armPose);
  const IkChain limb = chainEndingAt(s, 3, 2);
  std::vector<glm::dquat> pose = start;
  measure(out, "rig.ik_two_bone", "solveTwoBone of the upper arm and forearm on a posed body, with a pole", [&] {
    pose.assign(start.begin(), start.end());
    solveTwoBone(s, pose, limb, target, {500, 200, -100});
  });
});

}  // namespace
