// Weight knots lie along the bone (0 = head .. 1 = tail) and far enough apart that a saved
// file (1e-6 grid along the bone) keeps them in order; checkSkeleton stays near linear in the
// number of bones and bindings.
#include <gtest/gtest.h>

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

TEST(SkeletonCheckCost, twenty_thousand_bindings_check_in_well_under_the_pairwise_time) {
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
  for (int i = 0; i < 20000; ++i) {
    ctx.partIds.push_back("p" + std::to_string(i));
    s.bindings.push_back({ctx.partIds.back(), "", "b" + std::to_string(i % 2000), "", {}});
  }
  auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(checkSkeleton(s, ctx), std::nullopt);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("checkSkeleton, 2000 bones and 20000 bindings: %.1f ms\n", ms);
  EXPECT_LT(ms, 100) << "pairwise checks took 687 ms";
  s.bindings.push_back(s.bindings.front());
  EXPECT_NE(checkSkeleton(s, ctx).value_or("").find("is bound twice"), std::string::npos);
}

}  // namespace ink
