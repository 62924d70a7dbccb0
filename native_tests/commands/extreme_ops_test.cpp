// Extreme and channel operations on bare models.
#include <gtest/gtest.h>

#include "core/commands/channel_ops.hpp"
#include "core/commands/extreme_ops.hpp"
#include "native_tests/model/model_fixtures.hpp"

namespace ink {

using namespace ink::test;

namespace {
DocumentModel twoExtremes() {
  DocumentModel m = makeDocumentModel("m", "house");
  m.extremes.push_back(extremeAt("front", {0, 0}, houseCurves(0, 0)));
  m.extremes.push_back(extremeAt("side", {90, 0}, houseCurves(90, 0)));
  return m;
}
}  // namespace

TEST(ExtremeOps, the_nearest_extreme_wraps_yaw_round_360) {
  DocumentModel m = twoExtremes();
  EXPECT_EQ(nearestExtreme(m, {350, 0}), 0u);
  EXPECT_EQ(nearestExtreme(m, {60, 0}), 1u);
  EXPECT_NEAR(channelDistance(m, {350, 0}, {10, 0}), 20.0 / 360.0, 1e-12);
}

TEST(ExtremeOps, a_new_extreme_is_a_copy_of_the_nearest_with_a_fresh_id) {
  DocumentModel m = twoExtremes();
  StepsPlan p = planCreateExtreme(m, "e9", {80, 20});
  ASSERT_TRUE(p.ok()) << p.error();
  std::vector<DocumentModel> models{m};
  ASSERT_TRUE(applySteps(models, p.value()));
  const Extreme& e = models[0].extremes.back();
  EXPECT_EQ(e.id, "e9");
  EXPECT_EQ(e.curves, m.extremes[1].curves);
  EXPECT_EQ(e.coords, (std::vector<double>{80, 20}));
}

TEST(ExtremeOps, a_copy_of_a_generated_version_is_the_animators) {
  DocumentModel m = twoExtremes();
  m.extremes[1].generated = GeneratedExpression{"smile", 42};
  StepsPlan p = planCreateExtreme(m, "e9", {80, 20});
  ASSERT_TRUE(p.ok()) << p.error();
  std::vector<DocumentModel> models{m};
  ASSERT_TRUE(applySteps(models, p.value()));
  EXPECT_EQ(models[0].extremes.back().curves, m.extremes[1].curves);
  EXPECT_FALSE(models[0].extremes.back().generated.has_value());
}

TEST(ExtremeOps, duplicate_coords_and_the_last_extreme_are_refused) {
  DocumentModel m = twoExtremes();
  EXPECT_FALSE(planCreateExtreme(m, "x", {-270, 0}).ok());  // = yaw 90
  EXPECT_FALSE(planMoveExtreme(m, "front", {90, 0}).ok());
  EXPECT_TRUE(planMoveExtreme(m, "front", {0, 0}).ok());  // onto itself: fine, nothing to do
  EXPECT_TRUE(planDeleteExtreme(m, "side").ok());
  m.extremes.pop_back();
  StepsPlan last = planDeleteExtreme(m, "front");
  EXPECT_FALSE(last.ok());
  EXPECT_FALSE(last.error().empty());
}

TEST(ChannelOps, adding_a_channel_gives_every_extreme_its_default_and_reverts) {
  DocumentModel m = twoExtremes();
  StepsPlan p = planAddChannel(m, "c1", "smile", -1, 1, 0.25);
  ASSERT_TRUE(p.ok());
  std::vector<DocumentModel> models{m};
  ASSERT_TRUE(applySteps(models, p.value()));
  for (const Extreme& e : models[0].extremes) EXPECT_EQ(e.coords.back(), 0.25);
  EXPECT_EQ(models[0].channels.back().id, "c1");
  EXPECT_FALSE(planRemoveChannel(models[0], "yaw").ok());
  EXPECT_TRUE(planRemoveChannel(models[0], "c1").ok());
  revertSteps(models, p.value());
  EXPECT_EQ(models[0], m);
}

}  // namespace ink
