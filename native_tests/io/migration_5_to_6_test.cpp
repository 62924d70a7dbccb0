// The step from format 5 (the camera's output) to format 6 (tips turned and stretched by the
// pen's tilt; the airbrush's flow in ticks of time), alone and through loadProject with the
// checked-in format-5 example.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"
#include "skeleton_fixtures.hpp"

namespace ink {

namespace {
// In format 5 "tiltTurns", "tiltStretch" and "lean" were unknown fields: opened as format 5
// they must not turn or stretch anything, whatever they hold.
const char* kFormat5WithLaterNames = R"({"format":"inkbetween","version":5,"strokes":[{"id":"s1","path":{
  "points":[0,0,10,0,20,0,30,0],"widths":[4,4,4,4],"alphas":[1,1,1,1]},"lean":"sideways",
  "style":{"brush":{"kind":"paint","tiltTurns":"yes","tiltStretch":7}}}]})";

void expectUntilted(const Document& d) {
  ASSERT_EQ(d.strokes.size(), 1u);
  EXPECT_FALSE(d.strokes[0].style.brush.tiltTurns);
  EXPECT_EQ(d.strokes[0].style.brush.tiltStretch, 0.0f);
  EXPECT_TRUE(d.strokes[0].lean.empty());
}

const bool registeredFormat5 = test::registerMigrationCase({5, kFormat5WithLaterNames, expectUntilted});

}  // namespace

TEST(Migration5To6, is_the_fifth_step_of_the_real_table_and_reaches_format_6) {
  ASSERT_GE(io::projectMigrations().steps.size(), 5u);
  EXPECT_EQ(io::projectMigrations().steps[4].from, 5);
  EXPECT_GE(kFormatVersion, 6);
  EXPECT_TRUE(registeredFormat5);
}

TEST(Migration5To6, turns_tilt_off_and_keeps_every_resting_flow_dab_as_a_tick_interval) {
  Document d = test::tiltDocument();
  ASSERT_TRUE(io::projectMigrations().steps[4].fill(d).ok());
  Document expected = test::withFlowAsTicks(test::outputDocument());
  expected.name = d.name;
  EXPECT_EQ(d, expected);
  // Resting flow 0.5, 0.5 (two dabs at the middle) then 0.75 (one): three intervals, two of
  // them at the middle and one spread from there to 0.75.
  Document one;
  one.strokes.push_back(test::tiltDocument().strokes[0]);
  one.strokes[0].flow = {0.5f, 0.5f, 0.75f};
  ASSERT_TRUE(io::projectMigrations().steps[4].fill(one).ok());
  EXPECT_EQ(one.strokes[0].flow, (std::vector<float>{0.5f, 0.5f, 0.5f, 0.75f}));
}

TEST(Migration5To6, tilt_fields_a_format_5_reader_ignored_keep_meaning_nothing) {
  LoadResult r = loadProject(kFormat5WithLaterNames);
  ASSERT_TRUE(r.ok()) << r.error();
  expectUntilted(r.value());
  std::string v6 = kFormat5WithLaterNames;
  v6.replace(v6.find("\"version\":5"), 11, "\"version\":6");
  LoadResult refused = loadProject(v6);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().rfind("strokes[0].lean: expected an array of lean components", 0), 0u) << refused.error();
}

TEST(Migration5To6, the_format_5_example_opens_untilted_with_its_flow_as_ticks_and_saves_as_the_current_format) {
  LoadResult r = loadProject(test::readTestFile("example-v5.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::withFlowAsTicks(test::outputDocument()));
  const std::string saved = saveProject(r.value());
  EXPECT_EQ(saved.rfind(test::currentHeader(), 0), 0u) << saved.substr(0, 40);
  EXPECT_EQ(saved.find("tiltTurns"), std::string::npos);
  EXPECT_EQ(saved.find("\"lean\""), std::string::npos);
}

TEST(Migration5To6, tilt_settings_and_lean_tracks_out_of_range_are_refused_with_their_path) {
  const std::string start = test::currentHeader() + R"("strokes":[{"id":"s1","path":{"points":[0,0,10,0,20,0,30,0],
    "widths":[4,4,4,4],"alphas":[1,1,1,1]},)";
  struct Case {
    const char* rest;
    const char* error;
  } cases[] = {
      {R"("lean":[0,0,1.5,0]})", "strokes[0].lean[2]: 1.5 is outside -1..1"},
      {R"("lean":[0,0,0.5]})", "strokes[0].lean: an odd number of lean components (x, y pairs)"},
      {R"("lean":[0.5,0.5]})", "strokes[0].lean: a lean track needs at least two knots (one at each end)"},
      {R"("style":{"brush":{"kind":"paint","tiltStretch":1.25}}})", "strokes[0].style.brush.tiltStretch: 1.25 is outside 0..1"},
      {R"("style":{"brush":{"kind":"paint","tiltTurns":1}}})", "strokes[0].style.brush.tiltTurns: expected true or false, got a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.rest);
    LoadResult r = loadProject(start + c.rest + "]}");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), c.error);
  }
  std::string many = start + R"("lean":[)";
  for (int i = 0; i < 2 * 257; ++i) many += i ? ",0" : "0";
  LoadResult r = loadProject(many + "]}]}");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "strokes[0].lean: more than 256 lean knots (the limit)");
}

}  // namespace ink
