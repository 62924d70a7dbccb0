// The robust variant against the ratio form where the dissertation shows the ratio form's
// artefact (fig. 6.4g: a mouth crossing the face outline): a turn toward the profile.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/face/expression_generation.hpp"
#include "native_tests/face/viewpoint_faces.hpp"

namespace ink {
namespace {

using namespace test::viewpoints;

// How far the curve goes outside the head outline (a circle of kHeadRadius about 0), px, and
// at how many of its points sampled 32 to a segment.
struct Outside {
  double farthest = 0;
  int samples = 0;
};
Outside outsideHead(const StrokePath& p) {
  Outside o;
  for (std::size_t s = 0; s < p.segmentCount(); ++s)
    for (int k = 0; k <= 32; ++k) {
      const double beyond = glm::length(p.segment(s).at(k / 32.0)) - kHeadRadius;
      if (beyond > 0) o.farthest = std::max(o.farthest, beyond), ++o.samples;
    }
  return o;
}

double largestError(const StrokePath& a, const StrokePath& truth) {
  double e = 0;
  for (std::size_t i = 0; i < a.points.size() && i < truth.points.size(); ++i) e = std::max(e, glm::length(a.points[i] - truth.points[i]));
  return e;
}

// Measured on the curves themselves: each generated lip sampled 32 times per segment, a sample
// outside when its distance from the head's centre exceeds the outline's radius (the outline is
// that circle in every view); the ground truth is the smile's 3D points seen from the hint's view.
TEST(ExpressionRobust, a_tilted_three_quarter_hint_the_ratio_form_crosses_the_outline_the_robust_form_does_not) {
  const double yaw = 45, roll = 30;  // a head turned and tilted: the mouth line slants in the hint
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "s0", at(m, 0, 0, {100}), faceCurves(0, 0, smile));
  addExtreme(m, "nk", at(m, yaw, 0), faceCurves(yaw, 0, neutralFace, roll));
  const std::vector<Stroke> truth = faceCurves(yaw, 0, smile, roll);
  auto measure = [&](ExpressionMethod method, Outside& outside, double& error) {
    const ExpressionGeneration g = generateExpressions(m, method);
    ASSERT_EQ(g.made.size(), 1u);
    for (int c = 1; c <= 2; ++c) {
      const StrokePath& p = g.made[0].extreme.curves[c].path;
      const Outside o = outsideHead(p);
      outside.farthest = std::max(outside.farthest, o.farthest), outside.samples += o.samples;
      error = std::max(error, largestError(p, truth[c].path));
    }
  };
  Outside ratio, robust;
  double ratioError = 0, robustError = 0;
  measure(ExpressionMethod::Ratio, ratio, ratioError);
  measure(ExpressionMethod::Robust, robust, robustError);
  // The diagonal ratio cannot turn a displacement: the smile's lift at the mouth's corners,
  // where the neutral's local y is near zero, is scaled by the slant instead.
  EXPECT_GT(ratio.farthest, 10.0);
  EXPECT_GT(ratio.samples, 10);
  EXPECT_EQ(robust.samples, 0) << robust.farthest << " px outside";
  EXPECT_LT(robustError, 2.0);
  EXPECT_GT(ratioError, 10 * robustError);
}

TEST(ExpressionRobust, a_plain_turn_is_carried_within_a_couple_of_px_of_the_truth) {
  for (double yaw : {30.0, 60.0, 85.0}) {
    Model m = faceModel({{"smile", {"mouth"}}});
    addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
    addExtreme(m, "s0", at(m, 0, 0, {100}), faceCurves(0, 0, smile));
    addExtreme(m, "nk", at(m, yaw, 0), faceCurves(yaw, 0));
    const std::vector<Stroke> truth = faceCurves(yaw, 0, smile);
    const ExpressionGeneration g = generateExpressions(m);
    ASSERT_EQ(g.made.size(), 1u);
    for (int c = 1; c <= 2; ++c) EXPECT_LT(largestError(g.made[0].extreme.curves[c].path, truth[c].path), 2.0) << yaw;
  }
}

}  // namespace
}  // namespace ink
