// The step from format 6 to format 7 (joint limits of point groups, drawn arcs of motion on the
// timeline), alone and through loadProject with the checked-in format-6 example; format 7's
// limits and paths saved, reloaded and refused when they are not limits or make no path.
#include <gtest/gtest.h>

#include "core/io/migration_6_to_7.hpp"
#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"
#include "motion_path_fixtures.hpp"
#include "skeleton_fixtures.hpp"

namespace ink {

namespace {
// In format 6 "motionPaths" was an unknown field of the timeline and "limits" one of a group:
// opened as format 6 they move and limit nothing, whatever they hold (here even a range the
// wrong way round). The format-6 fixture as format 6 wrote it, with the fields added.
std::string format6WithLaterNames() {
  std::string text = saveProject(test::tiltDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":6");  // the current version, two digits
  text.insert(text.find("\"timeline\":{") + 12, "\"motionPaths\":\"a bee line\",");
  text.insert(text.find("\"id\":\"g25\"") + 10, ",\"limits\":{\"on\":true,\"min\":90,\"max\":-90}");
  return text;
}

void expectNoPaths(const Document& d) {
  EXPECT_TRUE(d.timeline.motionPaths.empty());
  EXPECT_EQ(d.scene.instances, test::tiltDocument().scene.instances);
}

void expectNothingAdded(const Document& d) {
  expectNoPaths(d);
  EXPECT_EQ(d.groups, test::tiltDocument().groups);
  for (const PointGroup& g : d.groups) EXPECT_FALSE(g.limits.on);
}

const bool registeredFormat6 = test::registerMigrationCase({6, format6WithLaterNames(), expectNothingAdded});

// A small format-6 file whose group carries later limits, for the group part alone.
const char* kGroupWithLaterLimits = R"({"format":"inkbetween","version":6,"strokes":[{"id":"s1","path":{
  "points":[0,0,10,0,20,0,30,0],"widths":[4,4,4,4],"alphas":[1,1,1,1]}}],
  "groups":[{"id":"g2","name":"arm","spans":[{"curve":"s1","from":0,"to":1}],"anchor":[0,0],
  "limits":{"on":true,"min":90,"max":-90}}]})";

std::string v7(std::string text) {
  text.replace(text.find("\"version\":6"), 11, "\"version\":7");
  return text;
}

}  // namespace

TEST(Migration6To7, is_the_sixth_step_of_the_real_table_and_reaches_format_7) {
  ASSERT_GE(io::projectMigrations().steps.size(), 6u);
  EXPECT_EQ(io::projectMigrations().steps[5].from, 6);
  EXPECT_GE(kFormatVersion, 7);
  EXPECT_TRUE(registeredFormat6);
}

TEST(Migration6To7, frees_every_group_of_the_sketch_layer_and_of_every_model) {
  Document d = test::groupLimitsDocument();
  ASSERT_TRUE(io::sixToSevenGroupLimits(d).ok());
  Document expected = test::tiltDocument();
  expected.name = d.name;
  EXPECT_EQ(d, expected);
}

TEST(Migration6To7, limits_a_format_6_reader_ignored_keep_meaning_nothing) {
  LoadResult r = loadProject(kGroupWithLaterLimits);
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().groups.size(), 1u);
  EXPECT_EQ(r.value().groups[0].limits, GroupLimits{});
  std::string seven = kGroupWithLaterLimits;
  seven.replace(seven.find("\"version\":6"), 11, "\"version\":7");
  LoadResult refused = loadProject(seven);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "groups[0].limits: the least angle 90 is above the greatest -90 (a format-7 file)") << refused.error();
}

TEST(Migration6To7, the_fill_leaves_no_path_and_changes_nothing_else) {
  Document d = test::tiltDocument();
  d.timeline.motionPaths.push_back({"i1", {}, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}});
  ASSERT_TRUE(io::projectMigrations().steps[5].fill(d).ok());
  EXPECT_EQ(d, test::tiltDocument());
}

TEST(Migration6To7, a_motion_paths_field_a_format_6_reader_ignored_keeps_meaning_nothing) {
  LoadResult r = loadProject(format6WithLaterNames());
  ASSERT_TRUE(r.ok()) << r.error();
  expectNoPaths(r.value());
  LoadResult refused = loadProject(v7(format6WithLaterNames()));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().rfind("timeline.motionPaths: expected an array of motion paths", 0), 0u) << refused.error();
}

TEST(Migration6To7, the_format_6_example_opens_without_paths_and_saves_as_format_7) {
  LoadResult r = loadProject(test::readTestFile("example-v6.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::tiltDocument());
  const std::string saved = saveProject(r.value());
  EXPECT_EQ(saved.rfind(test::currentHeader(), 0), 0u) << saved.substr(0, 40);
  EXPECT_EQ(saved.find("motionPaths"), std::string::npos);
  EXPECT_EQ(saved.find("\"limits\":{\"on\""), std::string::npos);
}

TEST(Migration6To7, a_path_survives_save_and_reload) {
  const Document d = test::motionPathDocument();
  const std::string text = saveProject(d);
  EXPECT_NE(text.find("\"motionPaths\":["), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().timeline.motionPaths, d.timeline.motionPaths);
  EXPECT_EQ(saveProject(r.value()), text);
}

TEST(Migration6To7, paths_that_make_no_path_are_refused_with_their_place) {
  // The format-7 fixture's paths replaced by each case (its first instance is "i16").
  const std::string good = saveProject(test::motionPathDocument());
  const std::size_t at = good.find("\"motionPaths\":");
  const std::size_t end = good.find("\n]", at) + 2;
  ASSERT_EQ(test::motionPathDocument().scene.instances.at(0).id, "i16");
  struct Case {
    const char* paths;
    const char* error;
  };
  const Case cases[] = {
      {R"([{"instance":"i16","curve":[5,5]}])", "timeline.motionPaths[0].curve: a path is at least one curve segment"},
      {R"([{"instance":"i16","curve":[5,5,5,5,5,5,5,5]}])", "timeline.motionPaths[0].curve: a path needs more than one place"},
      {R"([{"instance":"i16","curve":[0,0,1,0,2,0]}])", "timeline.motionPaths[0].curve: a path is at least one curve segment"},
      {R"([{"instance":"i16","curve":[0,0,1,0,2,0,3e7,0]}])", "timeline.motionPaths[0].curve: a path's points are finite"},
      {R"([{"instance":"i16","curve":[0,0,1,0,2,0,3,0,4]}])", "timeline.motionPaths[0].curve: expected x, y pairs"},
      {R"([{"curve":[0,0,1,0,2,0,3,0]}])", "timeline.motionPaths[0].instance: required field is missing"},
      {R"([{"instance":"i16"}])", "timeline.motionPaths[0].curve: required field is missing"},
      {R"([{"instance":"i9","curve":[0,0,1,0,2,0,3,0]}])", "timeline.motionPaths[0].instance: no instance \"i9\""},
      {R"([{"instance":"i16","curve":[0,0,1,0,2,0,3,0]},{"instance":"i16","curve":[0,0,1,0,2,0,3,0]}])",
       "timeline.motionPaths[1].instance: instance \"i16\" has another path"},
      {R"([{"instance":"i16","drawn":[0,"x"],"curve":[0,0,1,0,2,0,3,0]}])", "timeline.motionPaths[0].drawn"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.paths);
    std::string text = good;
    text.replace(at, end - at, std::string("\"motionPaths\":") + c.paths);
    LoadResult r = loadProject(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().rfind(c.error, 0), 0u) << r.error();
  }
  std::string one = good;
  one.replace(at, end - at, R"("motionPaths":[{"instance":"i16","curve":[0,0,1,0,2,0,3,0]}])");
  LoadResult r = loadProject(one);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().timeline.motionPaths.size(), 1u);
}

TEST(Migration6To7, bad_limits_are_refused_with_their_path_and_lose_nothing) {
  const std::string start = test::currentHeader() + R"("strokes":[{"id":"s1","path":{"points":[0,0,10,0,20,0,30,0],
    "widths":[4,4,4,4],"alphas":[1,1,1,1]}}],"groups":[{"id":"g2","name":"arm","spans":[{"curve":"s1","from":0,"to":1}],
    "anchor":[0,0],"limits":)";
  struct Case {
    const char* limits;
    const char* error;
  };
  const Case cases[] = {
      {R"({"on":true,"min":30,"max":-30})", "groups[0].limits: the least angle 30 is above the greatest -30"},
      {R"({"on":true,"min":-1e9,"max":30})", "groups[0].limits.min: -1e9 is outside -360..360"},
      {R"({"on":true,"min":-30,"max":1e999})", "groups[0].limits.max: 1e999 is not a finite number"},
      {R"({"on":true,"min":NaN,"max":30})", "groups[0].limits.min: malformed JSON"},
      {R"({"on":"yes","min":-30,"max":30})", "groups[0].limits.on: expected"},
      {R"({"on":true,"max":30})", "groups[0].limits.min: required field is missing"},
      {R"([-30,30])", "groups[0].limits: expected an object {on, min, max} (degrees)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.limits);
    LoadResult r = loadProject(start + c.limits + "}]}");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().rfind(c.error, 0), 0u) << r.error();
  }
}

}  // namespace ink
