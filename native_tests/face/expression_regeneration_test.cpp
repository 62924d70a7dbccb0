// One generation makes every missing version (5 emotions x 4 viewpoints from 5 versions and 3
// hints); generating again replaces its own versions, keeps the ones the animator edited and
// never touches drawn ones.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/face/expression_fingerprint.hpp"
#include "core/face/expression_generation.hpp"
#include "native_tests/face/viewpoint_faces.hpp"

namespace ink {
namespace {

using namespace test::viewpoints;

const char* const kEmotions[] = {"smile", "frown", "surprise", "anger", "sadness"};

// Each emotion a different 3D change of mouth and brows.
Emotion emotionNumber(int k) {
  return [k](P3 p) {
    const double s = 0.6 + 0.2 * k;
    return p.y > 0 ? onHead(p.x * (1 + 0.05 * k), p.y + (k % 2 ? 8 : -8) * s * (p.x / 40) * (p.x / 40))
                   : onHead(p.x, p.y - 4 * k + 6);
  };
}

// Neutral and five emotions at the front, hints at yaw 45, yaw 90 and pitch 30 (a tilt).
Model fiveEmotionFace() {
  std::vector<std::pair<std::string, std::vector<std::string>>> channels;
  for (const char* e : kEmotions) channels.push_back({e, {"mouth", "brows"}});
  Model m = faceModel(channels);
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  for (int k = 0; k < 5; ++k) {
    std::vector<double> d(5, 0.0);
    d[k] = 100;
    addExtreme(m, "d" + std::to_string(k), at(m, 0, 0, d), faceCurves(0, 0, emotionNumber(k)));
  }
  addExtreme(m, "h45", at(m, 45, 0), faceCurves(45, 0));
  addExtreme(m, "h90", at(m, 90, 0), faceCurves(90, 0));
  addExtreme(m, "hX30", at(m, 0, 30), faceCurves(0, 30));
  return m;
}

// What the command does with a generation: new versions get fresh ids, replacements their own.
void apply(Model& m, const ExpressionGeneration& g, int& nextId) {
  for (const GeneratedVersion& v : g.replaced) m.extremes[*v.replaces] = v.extreme;
  for (const GeneratedVersion& v : g.made) {
    m.extremes.push_back(v.extreme);
    m.extremes.back().id = "g" + std::to_string(nextId++);
  }
}

int versionsOf(const Model& m, std::size_t channel) {
  return int(std::count_if(m.extremes.begin(), m.extremes.end(), [&](const Extreme& e) { return e.coords[channel] > 0; }));
}

TEST(ExpressionRegeneration, five_emotions_four_viewpoints_twenty_versions_from_five_plus_three_drawings) {
  Model m = fiveEmotionFace();
  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(g.problems.empty());
  ASSERT_EQ(g.made.size(), 15u);  // 5 emotions x 3 new viewpoints
  int next = 1;
  apply(m, g, next);
  int total = 0;
  for (std::size_t c = 2; c < 7; ++c) {
    EXPECT_EQ(versionsOf(m, c), 4) << kEmotions[c - 2];
    total += versionsOf(m, c);
  }
  EXPECT_EQ(total, 20);
  // The tilt hint works as the turns do: the version there is the hint's tilt.
  const auto tilt = std::find_if(g.made.begin(), g.made.end(), [](const GeneratedVersion& v) { return v.extreme.coords[1] == 30; });
  ASSERT_NE(tilt, g.made.end());
  EXPECT_EQ(tilt->name, "mouth and brows smile 100 % at Y 0°, X 30°");
  for (const GeneratedVersion& v : g.made) {
    ASSERT_TRUE(v.extreme.generated.has_value());
    const Channel& c = m.channels[*m.channelIndex(v.extreme.generated->channelId)];
    EXPECT_EQ(v.extreme.generated->fingerprint, expressionFingerprint(m, v.extreme, c.partIds));
  }
}

TEST(ExpressionRegeneration, a_second_generation_replaces_its_own_skips_an_edited_one_never_touches_drawn_ones) {
  Model m = fiveEmotionFace();
  int next = 1;
  apply(m, generateExpressions(m), next);
  // The animator edits one generated version (moves a lip's point) and draws another by hand.
  auto edited = std::find_if(m.extremes.begin(), m.extremes.end(), [&](const Extreme& e) {
    return e.generated && e.coords == std::vector<double>{90, 0, 100, 0, 0, 0, 0};
  });
  ASSERT_NE(edited, m.extremes.end());
  for (Stroke& s : edited->curves)
    if (s.id == "lipUp") s.path.points[2].y += 5;
  auto drawn = std::find_if(m.extremes.begin(), m.extremes.end(), [&](const Extreme& e) {
    return e.generated && e.coords == std::vector<double>{45, 0, 0, 100, 0, 0, 0};
  });
  ASSERT_NE(drawn, m.extremes.end());
  drawn->generated.reset();
  const Model before = m;
  // A hint redrawn changes what the others are made from.
  for (Stroke& s : m.extremes[*m.extremeIndex("h45")].curves)
    if (s.id == "lipLow") s.path.points[3].y += 2;

  const ExpressionGeneration g = generateExpressions(m);
  EXPECT_TRUE(g.made.empty());
  EXPECT_EQ(g.replaced.size(), 13u);
  EXPECT_EQ(g.keptEdited, std::vector<std::string>{"mouth and brows smile 100 % at Y 90°, X 0°"});
  EXPECT_EQ(g.keptDrawn, std::vector<std::string>{"mouth and brows frown 100 % at Y 45°, X 0°"});
  int changed = 0;
  for (const GeneratedVersion& v : g.replaced) {
    const Extreme& old = before.extremes[*v.replaces];
    ASSERT_TRUE(old.generated.has_value());
    EXPECT_EQ(v.extreme.id, old.id);
    EXPECT_EQ(v.extreme.coords, old.coords);
    changed += !v.unchanged;
    EXPECT_EQ(v.unchanged, v.extreme == old);
  }
  EXPECT_EQ(changed, 4);  // the other four emotions at yaw 45 follow the redrawn hint
}

TEST(ExpressionRegeneration, generating_twice_over_an_unchanged_model_changes_nothing) {
  Model m = fiveEmotionFace();
  int next = 1;
  apply(m, generateExpressions(m), next);
  const ExpressionGeneration g = generateExpressions(m, ExpressionMethod::Robust);
  EXPECT_TRUE(g.made.empty());
  EXPECT_EQ(g.replaced.size(), 15u);
  for (const GeneratedVersion& v : g.replaced) EXPECT_TRUE(v.unchanged) << v.name;
}

TEST(ExpressionRegeneration, an_intermediate_degree_drawn_at_vp0_is_generated_at_every_hint_too) {
  Model m = faceModel({{"smile", {"mouth"}}});
  addExtreme(m, "n0", at(m, 0, 0), faceCurves(0, 0));
  addExtreme(m, "s100", at(m, 0, 0, {100}), faceCurves(0, 0, smile));
  addExtreme(m, "s40", at(m, 0, 0, {40}), faceCurves(0, 0, [](P3 p) { return onHead(p.x * 1.02, p.y - 3 * (p.x / 40) * (p.x / 40)); }));
  addExtreme(m, "h", at(m, 60, 0), faceCurves(60, 0));
  const ExpressionGeneration g = generateExpressions(m);
  ASSERT_EQ(g.made.size(), 2u);
  EXPECT_EQ(g.made[0].name, "mouth smile 40 % at Y 60°, X 0°");
  EXPECT_EQ(g.made[1].name, "mouth smile 100 % at Y 60°, X 0°");
}

}  // namespace
}  // namespace ink
