// Weight knots lie along the bone (0 = head .. 1 = tail) and far enough apart that a saved
// file (1e-6 grid along the bone) keeps them in order; checkSkeleton stays near linear in the
// number of bones and bindings.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "core/rig/skeleton_checks.hpp"

namespace ink {
namespace {

Skeleton twoBones(std::vector<WeightKnot> knots) {
  Skeleton s;
  Bone a, b;
  a.id = "b1";
  b.id = "b2";
  b.parentId = "b1";
  b.head = {50, 0, 0};
  a.length = b.length = 50;
  s.bones = {a, b};
  s.bindings = {{"p1", "", "b2", "b1", std::move(knots)}};
  return s;
}

const SkeletonContext kContext{{"p1"}, {}, {}, {}};

std::string problem(std::vector<WeightKnot> knots) {
  return checkSkeleton(twoBones(std::move(knots)), kContext).value_or("");
}

}  // namespace

TEST(WeightKnots, lie_from_the_head_to_the_tail) {
  EXPECT_EQ(problem({{0, 1, 0}, {1, 0, 1}}), "");
  EXPECT_NE(problem({{-0.1, 1, 0}, {1, 0, 1}}).find("knots lie from 0 (head) to 1 (tail)"), std::string::npos);
  EXPECT_NE(problem({{0, 1, 0}, {1.5, 0, 1}}).find("knot at 1.5"), std::string::npos);
}

TEST(WeightKnots, are_at_least_a_ten_thousandth_of_the_bone_apart) {
  EXPECT_EQ(problem({{0.5, 1, 0}, {0.5001, 0, 1}}), "");
  EXPECT_NE(problem({{0.5, 1, 0}, {0.50000001, 0, 1}}).find("closer than 0.0001"), std::string::npos);
}

// The check's cost grows about linearly with the bindings (pairwise it took 687 ms for 20,000):
// timed as a ratio of two sizes, best of three each, so a loaded machine slows both alike.
double bestCheckMs(int bindings) {
  Skeleton s;
  SkeletonContext ctx;
  for (int i = 0; i < 2000; ++i) {
    Bone b;
    b.id = "b" + std::to_string(i);
    b.parentId = i ? "b" + std::to_string(i - 1) : "";
    b.head = {i ? 10.0 : 0.0, 0, 0};
    b.length = 10;
    s.bones.push_back(b);
  }
  for (int i = 0; i < bindings; ++i) {
    ctx.partIds.push_back("p" + std::to_string(i));
    s.bindings.push_back({ctx.partIds.back(), "", "b" + std::to_string(i % 2000), "", {}});
  }
  double best = 1e9;
  for (int run = 0; run < 3; ++run) {
    auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(checkSkeleton(s, ctx), std::nullopt);
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  s.bindings.push_back(s.bindings.front());
  EXPECT_NE(checkSkeleton(s, ctx).value_or("").find("is bound twice"), std::string::npos);
  return best;
}

TEST(SkeletonCheckCost, grows_about_linearly_with_the_bindings_not_pairwise) {
  double small = bestCheckMs(1000), large = bestCheckMs(32000);
  std::printf("checkSkeleton, 2000 bones: 1000 bindings %.2f ms, 32000 bindings %.2f ms\n", small, large);
  // 32x the bindings: pairwise would cost about 1000x, linear 32x; the large case's maps miss
  // the caches of a loaded machine (ratios of 3-4x linear seen), hence the wide margin.
  EXPECT_LT(large / small, 400) << small << " ms, then " << large << " ms";
}

}  // namespace ink
