// What the generator refuses, and says: a channel with nothing to generate from, and hostile
// models (points that are no numbers, empty or missing curves, structures that do not match).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/face/expression_generation.hpp"
#include "core/model/common_segments.hpp"
#include "native_tests/face/viewpoint_faces.hpp"

namespace ink {
namespace {

using namespace test::viewpoints;

Model smileAndHint() {
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "s0", at(m, 0, 0, {100}), faceCurves(0, 0, smile));
  addExtreme(m, "nk", at(m, 60, 0), faceCurves(60, 0));
  return m;
}

bool nothingGenerated(const ExpressionGeneration& g) { return g.made.empty() && g.replaced.empty(); }

Stroke& curveIn(Model& m, const std::string& extreme, const std::string& curve) {
  for (Stroke& s : m.extremes[*m.extremeIndex(extreme)].curves)
    if (s.id == curve) return s;
  ADD_FAILURE() << "no curve " << curve << " in " << extreme;
  return m.extremes[0].curves[0];
}

TEST(ExpressionRefusals, a_channel_without_a_drawn_version_says_so) {
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "nk", at(m, 60, 0), faceCurves(60, 0));
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  ASSERT_EQ(g.problems.size(), 1u);
  EXPECT_NE(g.problems[0].find("smile: no version is drawn yet"), std::string::npos) << g.problems[0];
}

TEST(ExpressionRefusals, a_channel_without_a_hint_says_how_to_make_one) {
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "s0", at(m, 0, 0, {100}), faceCurves(0, 0, smile));
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  ASSERT_EQ(g.problems.size(), 1u);
  EXPECT_EQ(g.problems[0], "smile: no hint at another viewpoint: copy the neutral at Y 0°, X 0° to another Y or X rotation and redraw it there");
}

TEST(ExpressionRefusals, versions_without_a_neutral_at_their_viewpoint_say_so) {
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "s0", at(m, 0, 0, {100}), faceCurves(0, 0, smile));
  addExtreme(m, "nk", at(m, 60, 0), faceCurves(60, 0));
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  ASSERT_EQ(g.problems.size(), 1u);
  EXPECT_NE(g.problems[0].find("no neutral drawing at their viewpoint"), std::string::npos);
}

TEST(ExpressionRefusals, one_channel_failing_leaves_the_others_generating) {
  Model m = faceModel({{"smile", {"mouth"}}, {"surprise", {"brows"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "s0", at(m, 0, 0, {100, 0}), faceCurves(0, 0, smile));
  addExtreme(m, "nk", at(m, 60, 0), faceCurves(60, 0));
  const ExpressionGeneration g = generateExpressions(m);
  ASSERT_EQ(g.made.size(), 1u);
  ASSERT_EQ(g.problems.size(), 1u);
  EXPECT_EQ(g.problems[0].rfind("surprise:", 0), 0u);
}

TEST(ExpressionRefusals, a_model_without_emotion_channels_generates_nothing_and_says_nothing) {
  Model m = faceModel({});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  EXPECT_TRUE(g.problems.empty());
}

TEST(ExpressionRefusals, points_that_are_not_numbers_refuse_the_channel) {
  for (const char* extreme : {"n0", "s0", "nk"}) {
    Model m = smileAndHint();
    curveIn(m, extreme, "lipLow").path.points[1].x = std::numeric_limits<double>::quiet_NaN();
    const ExpressionGeneration g = generateExpressions(m);
    EXPECT_TRUE(nothingGenerated(g)) << extreme;
    ASSERT_EQ(g.problems.size(), 1u);
    EXPECT_NE(g.problems[0].find("curve lipLow of mouth in extreme " + std::string(extreme) + " has points that are not numbers"),
              std::string::npos)
        << g.problems[0];
  }
  Model m = smileAndHint();
  curveIn(m, "s0", "lipUp").path.widths[0] = std::numeric_limits<float>::infinity();
  EXPECT_TRUE(nothingGenerated(generateExpressions(m)));
}

TEST(ExpressionRefusals, empty_and_missing_curves_refuse_the_channel) {
  Model m = smileAndHint();
  curveIn(m, "nk", "lipUp").path = StrokePath{};
  ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  ASSERT_EQ(g.problems.size(), 1u);
  EXPECT_NE(g.problems[0].find("curve lipUp of mouth in extreme nk is empty"), std::string::npos);

  m = smileAndHint();
  auto& curves = m.extremes[*m.extremeIndex("s0")].curves;
  curves.erase(curves.begin() + 2);  // lipLow
  g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  EXPECT_NE(g.problems[0].find("curve lipLow of mouth in extreme s0 is missing"), std::string::npos);

  m = smileAndHint();
  curveIn(m, "n0", "lipUp").path.points.pop_back();  // not 3n + 1 control points
  g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  EXPECT_NE(g.problems[0].find("not a chain of cubic segments"), std::string::npos);

  m = smileAndHint();
  m.parts[1].curveIds.clear();
  g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  EXPECT_EQ(g.problems[0], "smile: part mouth has no curves; nothing generated for it");
}

TEST(ExpressionRefusals, a_channel_of_parts_the_model_lacks_says_so) {
  Model m = smileAndHint();
  m.channels[2].partIds = {"ears"};
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  EXPECT_EQ(g.problems[0], "smile: none of its parts is in the model");
}

TEST(ExpressionRefusals, extremes_with_the_wrong_number_of_coordinates_are_left_out) {
  Model m = smileAndHint();
  m.extremes[2].coords.pop_back();  // the hint: no longer a whole-model extreme the generator can place
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(nothingGenerated(g));
  EXPECT_NE(g.problems[0].find("no hint"), std::string::npos);
}

TEST(ExpressionRefusals, different_segment_counts_are_refined_to_one_structure) {
  // The smile's upper lip oversketched into six segments: every version is refined to the
  // union of the joints; the version at vp0 still traces the drawn smile.
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  std::vector<Stroke> s = faceCurves(0, 0, smile);
  const StrokePath drawn = s[1].path;
  StrokePath finer;
  for (std::size_t i = 0; i < drawn.segmentCount(); ++i) {
    auto [a, b] = drawn.segment(i).split(0.5);
    const float w[4] = {3, 3.5f, 3.5f, 3}, al[4] = {1, 1, 1, 1};
    finer.append(a, w, al), finer.append(b, w, al);
  }
  s[1].path = finer;
  addExtreme(m, "s0", at(m, 0, 0, {100}), s);
  addExtreme(m, "nk", at(m, 30, 0), faceCurves(0, 0));  // drawn as the neutral: the version is the smile
  const ExpressionGeneration g = generateExpressions(m);
  ASSERT_EQ(g.made.size(), 1u);
  const StrokePath& p = strokeOf(g.made[0].extreme, "lipUp")->path;
  const StrokePath& neutral = strokeOf(m.extremes[0], "lipUp")->path;
  const std::vector<StrokePath> common = commonSegments({&neutral, &finer, &neutral});
  ASSERT_GT(p.segmentCount(), finer.segmentCount());  // the neutral's joints joined the smile's
  ASSERT_EQ(p.segmentCount(), common[1].segmentCount());
  for (std::size_t i = 0; i < p.points.size(); ++i) EXPECT_NEAR(glm::length(p.points[i] - common[1].points[i]), 0, 1e-6) << i;
}

}  // namespace
}  // namespace ink
