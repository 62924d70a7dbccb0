// The phenomena through the studio, as the Gas panel drives it: New phenomenon ready for the
// pen, its two boundaries and acceleration curve drawn with the ordinary pen into its parts and
// cleared to be drawn again, a puff ticked as a component, settings as the file's "gas" object
// (refused whole with the field's path), the particle count at the playhead and why it draws
// nothing, undo of each, and all of it surviving save and open.
#include <gtest/gtest.h>

#include "core/io/gas_settings.hpp"
#include "native_tests/studio/studio_script.hpp"

namespace ink {

namespace {

const DocumentModel& phenomenonOf(const Studio& s, const std::string& id) {
  for (const DocumentModel& m : s.document().models)
    if (m.id == id) return m;
  static const DocumentModel none;
  return none;
}

const Part& gasPartOf(const DocumentModel& m, const std::string& id) {
  for (const Part& p : m.parts)
    if (p.id == id) return p;
  static const Part none;
  return none;
}

/// A studio with a phenomenon whose boundaries rise from the bottom of the paper and whose
/// acceleration curve climbs (faster at the end), drawn with the pen through the Gas panel's
/// calls; and a puff model. Returns the phenomenon's id.
std::string studioWithDrawnPhenomenon(Studio& s, std::string* puff = nullptr) {
  (void)s.resize(800, 600, 1);
  Result<std::string> id = s.newPhenomenon();
  EXPECT_TRUE(id.ok()) << id.error();
  EXPECT_TRUE(test::drawLine(s, {380, 500}, {340, 150}).ok());  // Boundary A is the current part
  EXPECT_TRUE(s.drawGasPart(id.value(), "boundaryB").ok());
  EXPECT_TRUE(test::drawLine(s, {420, 500}, {470, 150}).ok());
  EXPECT_TRUE(s.drawGasPart(id.value(), "acceleration").ok());
  EXPECT_TRUE(test::drawThrough(s, {{100, 560}, {200, 555}, {300, 540}, {400, 500}}).ok());
  Result<std::string> p = s.createModel("puff", false);
  EXPECT_TRUE(p.ok()) << p.error();
  if (puff) *puff = p.value();
  return id.value();
}

}  // namespace

TEST(StudioGas, new_phenomenon_is_one_undo_step_and_leaves_the_pen_on_boundary_a) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.createModel("puff", false).ok()) << "made while another model's drawing is edited";
  ASSERT_TRUE(test::drawLine(s, {100, 100}, {150, 120}).ok());
  Result<std::string> id = s.newPhenomenon();
  ASSERT_TRUE(id.ok()) << id.error();
  EXPECT_EQ(s.undoLabel(), "New phenomenon");
  const DocumentModel& m = phenomenonOf(s, id.value());
  ASSERT_TRUE(m.gas.isGas);
  EXPECT_EQ(s.selectedModel(), id.value());
  EXPECT_EQ(s.currentPart(), m.gas.boundaryA);
  EXPECT_EQ(s.shown(), Shown::Extreme) << "its rest extreme is on the paper, ready to draw in";
  EXPECT_EQ(s.view().panX, 400) << "its origin (where its instance stands) at the paper's centre";
  EXPECT_EQ(s.view().panY, 300);
  EXPECT_EQ(s.models().back().gas, true);
  EXPECT_EQ(s.models().front().gas, false);
  Result<GasInfo> info = s.gasInfo(id.value());
  ASSERT_TRUE(info.ok()) << info.error();
  EXPECT_EQ(info.value().problem, "draw Boundary A and Boundary B in an extreme");
  EXPECT_EQ(info.value().instances, 1);
  EXPECT_EQ(info.value().particles, 0);
  EXPECT_TRUE(s.canDraw());
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(s.document().models.size(), 1u);
  EXPECT_TRUE(s.document().scene.instances.empty());
}

TEST(StudioGas, the_pen_draws_the_path_into_its_parts_and_the_particles_follow) {
  Studio s;
  std::string puff;
  const std::string id = studioWithDrawnPhenomenon(s, &puff);
  const DocumentModel& m = phenomenonOf(s, id);
  EXPECT_EQ(gasPartOf(m, m.gas.boundaryA).curveIds.size(), 1u);
  EXPECT_EQ(gasPartOf(m, m.gas.boundaryB).curveIds.size(), 1u);
  EXPECT_EQ(gasPartOf(m, m.gas.acceleration).curveIds.size(), 1u);
  ASSERT_EQ(m.extremes.size(), 1u);
  EXPECT_EQ(m.extremes[0].curves.size(), 3u);
  // Drawn but no component yet: it says so, and counts its particles all the same.
  (void)s.goToFrame(24);
  Result<GasInfo> info = s.gasInfo(id);
  ASSERT_TRUE(info.ok()) << info.error();
  EXPECT_EQ(info.value().problem, "tick a component: a drawn model its particles are drawn with");
  EXPECT_DOUBLE_EQ(info.value().seconds, 1);
  EXPECT_GT(info.value().particles, 0);
  ASSERT_TRUE(s.setGasSettings(id, R"({"components": [")" + puff + R"("]})").ok());
  EXPECT_EQ(s.undoLabel(), "Phenomenon settings");
  info = s.gasInfo(id);
  EXPECT_EQ(info.value().problem, "");
  const int at24 = info.value().particles;
  // Twice the rate: more particles alive (none has reached the end of the path yet).
  ASSERT_TRUE(s.setGasSettings(id, R"({"rate": 40, "speedDeviation": 0})").ok());
  EXPECT_GT(s.gasInfo(id).value().particles, at24);
  (void)s.goToFrame(0);
  EXPECT_LE(s.gasInfo(id).value().particles, 1) << "at 0 s emission has just begun";
}

TEST(StudioGas, a_boundary_is_cleared_and_drawn_again) {
  Studio s;
  const std::string id = studioWithDrawnPhenomenon(s);
  const std::string first = gasPartOf(phenomenonOf(s, id), phenomenonOf(s, id).gas.boundaryA).curveIds.at(0);
  ASSERT_TRUE(s.clearGasPart(id, "boundaryA").ok());
  EXPECT_EQ(s.undoLabel(), "Clear Boundary A");
  EXPECT_TRUE(gasPartOf(phenomenonOf(s, id), phenomenonOf(s, id).gas.boundaryA).curveIds.empty());
  EXPECT_EQ(s.gasInfo(id).value().problem, "draw Boundary A and Boundary B in an extreme");
  ASSERT_TRUE(s.drawGasPart(id, "boundaryA").ok());
  EXPECT_EQ(s.selectedModel(), id);
  EXPECT_EQ(int(s.shown()), int(Shown::Extreme));
  EXPECT_TRUE(s.canDraw());
  const Result<> drawn = test::drawLine(s, {360, 520}, {300, 120});
  ASSERT_TRUE(drawn.ok()) << drawn.error();
  const Part& again = gasPartOf(phenomenonOf(s, id), phenomenonOf(s, id).gas.boundaryA);
  ASSERT_EQ(again.curveIds.size(), 1u);
  EXPECT_NE(again.curveIds[0], first);
  EXPECT_EQ(s.clearGasPart(id, "tail").error(), "no path part \"tail\" (the parts: boundaryA, boundaryB, acceleration)");
  EXPECT_FALSE(s.deletePart(id, phenomenonOf(s, id).gas.boundaryB).ok()) << "a path part cannot be deleted";
}

TEST(StudioGas, bad_settings_are_refused_whole_with_the_fields_path_and_change_nothing) {
  Studio s;
  const std::string id = studioWithDrawnPhenomenon(s);
  const std::string before = s.saveProject();
  const std::uint64_t revision = s.documentRevision();
  struct Case {
    const char* settings;
    const char* error;
  };
  const Case cases[] = {
      {R"({"rate": 30, "size": 0})", "size: 0 is outside 0.001..100"},
      {R"({"physics": {"bounce": 1.5}})", "physics.bounce: 1.5 is outside 0..1"},
      {R"({"components": ["m404"]})", "components[0]: no model m404"},
      {R"({"rate": "fast"})", "rate: expected a number, got a string"},
      {R"({"rate": 1e999})", "rate: "},
      {"not json", "top level: "},
      {R"({"outlines": "none"})", "outlines: expected \"each\" or \"common\", got \"none\""},
  };
  for (const Case& c : cases) {
    Result<> r = s.setGasSettings(id, c.settings);
    ASSERT_FALSE(r.ok()) << c.settings;
    EXPECT_EQ(r.error().rfind(c.error, 0), 0u) << c.settings << ": " << r.error();
  }
  EXPECT_EQ(s.documentRevision(), revision);
  EXPECT_EQ(s.saveProject(), before);
  EXPECT_FALSE(s.setGasSettings("m404", "{}").ok());
  EXPECT_FALSE(s.gasInfo("m404").ok());
}

TEST(StudioGas, the_rules_list_every_number_with_its_range) {
  Studio s;
  const std::vector<GasRuleInfo> rules = s.gasRules();
  ASSERT_EQ(rules.size(), 19u);
  EXPECT_EQ(rules[0].name, "rate");
  EXPECT_EQ(rules[0].hi, 1000);
  const auto bounce = std::find_if(rules.begin(), rules.end(), [](const GasRuleInfo& r) { return r.name == "bounce"; });
  ASSERT_NE(bounce, rules.end());
  EXPECT_TRUE(bounce->physics);
  EXPECT_DOUBLE_EQ(bounce->step, 0.0001);
}

TEST(StudioGas, a_phenomenon_survives_save_and_open_and_a_bad_file_leaves_the_project_as_it_was) {
  Studio s;
  std::string puff;
  const std::string id = studioWithDrawnPhenomenon(s, &puff);
  ASSERT_TRUE(s.setGasSettings(id, R"({"components": [")" + puff + R"("], "emission": "count", "count": 12,
                                      "physics": {"enabled": true, "groundY": 300}})").ok());
  (void)s.goToFrame(30);
  const GasInfo info = s.gasInfo(id).value();
  const std::string text = s.saveProject();
  Studio other;
  ASSERT_TRUE(other.openProject(text).ok());
  EXPECT_EQ(phenomenonOf(other, id).gas, phenomenonOf(s, id).gas);
  (void)other.goToFrame(30);
  EXPECT_EQ(other.gasInfo(id).value().particles, info.particles);
  EXPECT_EQ(other.gasInfo(id).value().settings, info.settings);
  // A hostile file is refused with the path, and the open project stays exactly as it was.
  std::string bad = text;
  const std::size_t at = bad.find("\"count\":12");
  ASSERT_NE(at, std::string::npos);
  bad.replace(at, 10, "\"count\":1e9");
  Result<> r = other.openProject(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find(".gas.count: expected an integer from 0 to 100000"), std::string::npos) << r.error();
  EXPECT_EQ(other.saveProject(), text);
}

TEST(StudioGas, deleting_the_component_unticks_it_in_one_undo_step) {
  Studio s;
  std::string puff;
  const std::string id = studioWithDrawnPhenomenon(s, &puff);
  ASSERT_TRUE(s.setGasSettings(id, R"({"components": [")" + puff + R"("], "afterPhysics": [")" + puff + R"("]})").ok());
  ASSERT_TRUE(s.deleteModel(puff).ok());
  EXPECT_TRUE(phenomenonOf(s, id).gas.components.empty());
  EXPECT_TRUE(phenomenonOf(s, id).gas.afterPhysics.empty());
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(phenomenonOf(s, id).gas.components, std::vector<std::string>{puff});
}

}  // namespace ink
