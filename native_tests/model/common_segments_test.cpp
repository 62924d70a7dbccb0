#include <gtest/gtest.h>

#include <limits>

#include "core/model/common_segments.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {
namespace {

// Distance from q to the path, and the width there.
std::pair<double, float> nearestOnPath(const StrokePath& path, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  float width = 0;
  for (std::size_t i = 0; i < path.segmentCount(); ++i) {
    Cubic c = path.segment(i);
    double t = c.nearestT(q), d = glm::length(c.at(t) - q);
    if (d < best) best = d, width = path.widthAt(i, t);
  }
  return {best, width};
}

// Every dense sample of `a` lies on `b` with the same width.
void expectTracesSame(const StrokePath& a, const StrokePath& b) {
  double worst = 0;
  float worstWidth = 0;
  for (std::size_t i = 0; i < a.segmentCount(); ++i)
    for (int k = 0; k <= 40; ++k) {
      double t = k / 40.0;
      auto [d, w] = nearestOnPath(b, a.segment(i).at(t));
      worst = std::max(worst, d);
      worstWidth = std::max(worstWidth, std::abs(w - a.widthAt(i, t)));
    }
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worstWidth, 1e-4f);
}

StrokePath oversketched() {  // the same stroke as `original`, redrawn with 5 segments
  return test::strokeThrough("c", {{0, 0}, {15, 12}, {35, 5}, {60, 20}, {70, 0}, {90, 10}}, 4.0, 1.0f, 7.0f).path;
}
StrokePath original() { return test::strokeThrough("c", {{0, 0}, {40, 30}, {80, 0}, {100, 20}}, 6.0).path; }

TEST(CommonSegments, versions_with_different_counts_end_with_equal_counts) {
  StrokePath a = original(), b = oversketched();
  auto common = commonSegments({&a, &b});
  ASSERT_EQ(common.size(), 2u);
  EXPECT_EQ(common[0].segmentCount(), common[1].segmentCount());
  EXPECT_GE(common[0].segmentCount(), 5u);
  EXPECT_EQ(common[0].widths.size(), common[0].points.size());
  EXPECT_EQ(common[1].alphas.size(), common[1].points.size());
}

TEST(CommonSegments, refinement_traces_the_same_curve_with_the_same_widths) {
  StrokePath a = original(), b = oversketched();
  auto common = commonSegments({&a, &b});
  expectTracesSame(a, common[0]);
  expectTracesSame(common[0], a);
  expectTracesSame(b, common[1]);
  expectTracesSame(common[1], b);
  EXPECT_EQ(common[0].points.front(), a.points.front());
  EXPECT_EQ(common[0].points.back(), a.points.back());
}

TEST(CommonSegments, original_joints_are_kept_bit_for_bit) {
  StrokePath a = original(), b = oversketched();
  auto common = commonSegments({&a, &b});
  for (std::size_t j = 0; j <= a.segmentCount(); ++j) {
    Vec2 joint = a.points[3 * j];
    bool found = false;
    for (std::size_t k = 0; k <= common[0].segmentCount(); ++k) found = found || common[0].points[3 * k] == joint;
    EXPECT_TRUE(found) << "joint " << j;
  }
}

TEST(CommonSegments, joints_correspond_by_normalised_arc_length) {
  StrokePath a = original(), b = oversketched();
  auto common = commonSegments({&a, &b});
  std::vector<double> sa = jointArcFractions(common[0]), sb = jointArcFractions(common[1]);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) EXPECT_NEAR(sa[k], sb[k], 1e-5) << k;
}

TEST(CommonSegments, equal_counts_are_left_untouched) {
  StrokePath a = original(), b = original();
  for (Vec2& p : b.points) p += Vec2{5, 7};
  auto common = commonSegments({&a, &b});
  EXPECT_EQ(common[0], a);
  EXPECT_EQ(common[1], b);
}

TEST(CommonSegments, a_dot_becomes_zero_length_segments_at_its_point) {
  StrokePath dot;
  dot.points = {{5, 5}};
  dot.widths = {3};
  dot.alphas = {0.5f};
  StrokePath b = oversketched();
  auto common = commonSegments({&dot, &b});
  EXPECT_EQ(common[0].segmentCount(), b.segmentCount());
  for (Vec2 p : common[0].points) EXPECT_EQ(p, (Vec2{5, 5}));
  for (float x : common[0].widths) EXPECT_EQ(x, 3.0f);
  for (float x : common[0].alphas) EXPECT_EQ(x, 0.5f);
}

TEST(CommonSegments, closed_curves_stay_closed) {
  StrokePath square = test::strokeThrough("s", {{0, 0}, {50, 0}, {50, 50}, {0, 50}, {0, 0}}, 2.0, 3.0f, 3.0f).path;
  StrokePath ring = test::strokeThrough("s", {{0, 0}, {40, -10}, {60, 20}, {40, 60}, {10, 55}, {-10, 20}, {0, 0}}, 5.0, 3.0f, 3.0f).path;
  auto common = commonSegments({&square, &ring});
  for (const StrokePath& p : common) {
    EXPECT_EQ(p.points.front(), p.points.back());
    EXPECT_EQ(p.segmentCount(), common[0].segmentCount());
  }
  expectTracesSame(square, common[0]);
  expectTracesSame(ring, common[1]);
}

TEST(CommonSegments, missing_widths_are_filled_and_empty_paths_stay_empty) {
  StrokePath a = original(), b = oversketched(), none;
  a.widths.clear();
  a.alphas.resize(2);
  auto common = commonSegments({&a, &none, &b});
  EXPECT_TRUE(common[1].empty());
  EXPECT_EQ(common[0].widths.size(), common[0].points.size());
  EXPECT_EQ(common[0].alphas.size(), common[0].points.size());
  EXPECT_EQ(common[0].segmentCount(), common[2].segmentCount());
}

TEST(CommonSegments, refine_at_splits_at_the_requested_arc_lengths) {
  StrokePath a = original();
  std::vector<double> s = jointArcFractions(a);
  std::vector<double> breaks = {0.0, 0.1, s[1], 0.5, s[2], 0.95, 1.0};
  std::sort(breaks.begin(), breaks.end());
  StrokePath r = refineAt(a, breaks);
  ASSERT_EQ(r.segmentCount(), breaks.size() - 1);
  std::vector<double> got = jointArcFractions(r);
  for (std::size_t k = 0; k < breaks.size(); ++k) EXPECT_NEAR(got[k], breaks[k], 1e-6);
  expectTracesSame(a, r);
}

}  // namespace
}  // namespace ink
