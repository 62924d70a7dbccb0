// The dissertation's identities (6.3.3) hold for generated versions: at vp0 the generated
// version is the drawn one, an emotion at 0 gives the hint, and the ratio form's three readings
// (6.3), (6.5) and (6.6) give the same points.
#include <gtest/gtest.h>

#include <cmath>

#include "core/face/expression_generation.hpp"
#include "core/face/viewpoint_transfer.hpp"
#include "native_tests/face/viewpoint_faces.hpp"

namespace ink {
namespace {

using namespace test::viewpoints;

constexpr ExpressionMethod kMethods[] = {ExpressionMethod::Robust, ExpressionMethod::Ratio};

// Neutral and smile at the front, one hint at `hintYaw` drawn as `hintCurves`.
Model smileFace(double hintYaw, std::vector<Stroke> hintCurves, const Emotion& emotion = smile) {
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "s0", at(m, 0, 0, {100}), faceCurves(0, 0, emotion));
  addExtreme(m, "nk", at(m, hintYaw, 0), std::move(hintCurves));
  return m;
}

void expectSamePoints(const StrokePath& a, const StrokePath& b, double tolerance) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_NEAR(a.points[i].x, b.points[i].x, tolerance) << "point " << i;
    EXPECT_NEAR(a.points[i].y, b.points[i].y, tolerance) << "point " << i;
  }
}

TEST(ExpressionExactness, generated_at_vp0_equals_the_drawn_version) {
  // A hint drawn exactly as the neutral (the same view, placed at yaw 30): the version there
  // must be the drawn smile, control point for control point.
  Model m = smileFace(30, faceCurves(0, 0));
  for (ExpressionMethod method : kMethods) {
    const ExpressionGeneration g = generateExpressions(m, method);
    ASSERT_TRUE(g.problems.empty()) << g.problems[0];
    ASSERT_EQ(g.made.size(), 1u);
    const Extreme& v = g.made[0].extreme;
    for (const char* id : {"lipUp", "lipLow"}) expectSamePoints(strokeOf(v, id)->path, strokeOf(m.extremes[1], id)->path, 1e-9);
    EXPECT_EQ(strokeOf(v, "lipUp")->path.widths, strokeOf(m.extremes[1], "lipUp")->path.widths);
  }
}

TEST(ExpressionExactness, an_emotion_drawn_as_the_neutral_gives_the_hint) {
  Model m = smileFace(60, faceCurves(60, 0), neutralFace);
  for (ExpressionMethod method : kMethods) {
    const ExpressionGeneration g = generateExpressions(m, method);
    ASSERT_EQ(g.made.size(), 1u);
    for (const char* id : {"lipUp", "lipLow"})
      expectSamePoints(strokeOf(g.made[0].extreme, id)->path, strokeOf(m.extremes[2], id)->path, 1e-9);
  }
}

TEST(ExpressionExactness, the_version_is_the_hint_with_the_channel_at_its_degree) {
  Model m = smileFace(60, faceCurves(60, 0));
  const ExpressionGeneration g = generateExpressions(m);
  ASSERT_EQ(g.made.size(), 1u);
  const Extreme& v = g.made[0].extreme;
  EXPECT_EQ(v.coords, at(m, 60, 0, {100}));
  ASSERT_TRUE(v.generated.has_value());
  EXPECT_EQ(v.generated->channelId, "c1");
  EXPECT_EQ(g.made[0].name, "mouth smile 100 % at Y 60°, X 0°");
  // Curves outside the channel's parts are the hint's, untouched.
  for (const char* id : {"head", "browL", "browR"}) EXPECT_EQ(*strokeOf(v, id), *strokeOf(m.extremes[2], id)) << id;
  // The mouth moved: the smile is carried over, not the hint copied.
  EXPECT_NE(strokeOf(v, "lipUp")->path, strokeOf(m.extremes[2], "lipUp")->path);
}

TEST(ExpressionExactness, ratio_form_eqs_6_3_6_5_and_6_6_agree) {
  Model m = smileFace(40, faceCurves(40, 0));
  const ExpressionGeneration g = generateExpressions(m, ExpressionMethod::Ratio);
  ASSERT_EQ(g.made.size(), 1u);
  auto points = [&](const Extreme& e) {
    std::vector<Vec2> out;
    for (const char* id : {"lipUp", "lipLow"}) {
      const StrokePath& p = strokeOf(e, id)->path;
      out.insert(out.end(), p.points.begin(), p.points.end());
    }
    return out;
  };
  const std::vector<Vec2> n0 = points(m.extremes[0]), e0 = points(m.extremes[1]), nk = points(m.extremes[2]);
  const std::vector<Vec2> generated = points(g.made[0].extreme);
  const ViewpointTransfer t(ExpressionMethod::Ratio, n0, nk);
  const PartFrame &f0 = t.neutralFrame(), &fk = t.hintFrame();
  const Vec2 emotionScale = t.scaleTo(e0, PartFrame{f0.origin, f0.nearZero});
  int compared = 0;
  for (std::size_t i = 0; i < n0.size(); ++i) {
    const Vec2 b = n0[i] - f0.origin;
    if (std::abs(b.x) < f0.nearZero.x || std::abs(b.y) < f0.nearZero.y) continue;  // the pure ratio's domain
    const DiagonalMap mv = t.viewpointMatrix(i), me = t.emotionMatrix(i, e0[i] - f0.origin, emotionScale);
    // (6.1) and (6.2): the matrices send the vp0 neutral onto the version and the hint.
    EXPECT_NEAR(glm::length(me(b) - (e0[i] - f0.origin)), 0, 1e-9);
    EXPECT_NEAR(glm::length(mv(b) - (nk[i] - fk.origin)), 0, 1e-9);
    const Vec2 eq63 = fk.origin + me(nk[i] - fk.origin);  // the emotion applied to the hint
    const Vec2 eq65 = fk.origin + mv(e0[i] - f0.origin);  // the viewpoint applied to the version
    const Vec2 eq66 = fk.origin + compose(mv, me)(b);     // both applied to the vp0 neutral
    EXPECT_NEAR(glm::length(eq63 - eq66), 0, 1e-9) << "point " << i;
    EXPECT_NEAR(glm::length(eq65 - eq66), 0, 1e-9) << "point " << i;
    EXPECT_NEAR(glm::length(generated[i] - eq66), 0, 1e-9) << "point " << i;
    ++compared;
  }
  EXPECT_GE(compared, 4);
}

TEST(ExpressionExactness, near_zero_coordinates_give_finite_bounded_points) {
  // A mouth whose middle joint sits exactly on the part's centroid in x (and nearly in y): a
  // pure ratio would divide by zero there. The hint moves it, the emotion moves it further.
  Model m = faceModel({{"smile", {"mouth"}}});
  auto mouth = [](double middleX, double middleY, double spread) {
    std::vector<Stroke> c = faceCurves(0, 0);
    c[1] = curveThrough("lipUp", {{-40, 50}, {middleX, middleY}, {40, 50}});
    c[2] = curveThrough("lipLow", {{-40 * spread, 50}, {0, 60}, {40 * spread, 50}});
    return c;
  };
  addExtreme(m, "n0", at(m, 0, 0), mouth(0, 53.0 + 1e-12, 1));
  addExtreme(m, "s0", at(m, 0, 0, {100}), mouth(0, 33, 1.2));
  addExtreme(m, "nk", at(m, 90, 0), mouth(25, 55, 0.4));
  for (ExpressionMethod method : kMethods) {
    const ExpressionGeneration g = generateExpressions(m, method);
    ASSERT_EQ(g.made.size(), 1u);
    const Extreme& hint = m.extremes[2];
    for (const char* id : {"lipUp", "lipLow"}) {
      const StrokePath& p = strokeOf(g.made[0].extreme, id)->path;
      for (std::size_t i = 0; i < p.points.size(); ++i) {
        ASSERT_TRUE(std::isfinite(p.points[i].x) && std::isfinite(p.points[i].y));
        // Within a head's size of where the hint has it: bounded, not blown up.
        EXPECT_LT(glm::length(p.points[i] - strokeOf(hint, id)->path.points[i]), kHeadRadius) << id << " " << i;
      }
    }
  }
}

}  // namespace
}  // namespace ink
