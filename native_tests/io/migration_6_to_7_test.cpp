// The step from format 6 (tilted tips) to format 7 (joint limits of point groups), alone and
// through loadProject with the checked-in format-6 example.
#include <gtest/gtest.h>

#include "core/io/migration_6_to_7.hpp"
#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"
#include "skeleton_fixtures.hpp"

namespace ink {

namespace {
// In format 6 "limits" on a group was an unknown field: opened as format 6 it must not limit
// anything, whatever it holds (here even a range the wrong way round).
const char* kWithLaterNames = R"({"format":"inkbetween","version":6,"strokes":[{"id":"s1","path":{
  "points":[0,0,10,0,20,0,30,0],"widths":[4,4,4,4],"alphas":[1,1,1,1]}}],
  "groups":[{"id":"g2","name":"arm","spans":[{"curve":"s1","from":0,"to":1}],"anchor":[0,0],
  "limits":{"on":true,"min":90,"max":-90}}]})";

void expectFree(const Document& d) {
  ASSERT_EQ(d.groups.size(), 1u);
  EXPECT_EQ(d.groups[0].limits, GroupLimits{});
  EXPECT_FALSE(d.groups[0].limits.on);
}

const bool registered = test::registerMigrationCase({6, kWithLaterNames, expectFree});

}  // namespace

TEST(Migration6To7, is_the_sixth_step_of_the_real_table_and_reaches_format_7) {
  ASSERT_EQ(io::projectMigrations().steps.size(), 6u);
  EXPECT_EQ(io::projectMigrations().steps[5].from, 6);
  EXPECT_EQ(kFormatVersion, 7);
  EXPECT_TRUE(registered);
}

TEST(Migration6To7, frees_every_group_of_the_sketch_layer_and_of_every_model) {
  Document d = test::groupLimitsDocument();
  ASSERT_TRUE(io::sixToSevenGroupLimits(d).ok());
  Document expected = test::tiltDocument();
  expected.name = d.name;
  EXPECT_EQ(d, expected);
}

TEST(Migration6To7, limits_a_format_6_reader_ignored_keep_meaning_nothing) {
  LoadResult r = loadProject(kWithLaterNames);
  ASSERT_TRUE(r.ok()) << r.error();
  expectFree(r.value());
  std::string v7 = kWithLaterNames;
  v7.replace(v7.find("\"version\":6"), 11, "\"version\":7");
  LoadResult refused = loadProject(v7);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "groups[0].limits: the least angle 90 is above the greatest -90") << refused.error();
}

TEST(Migration6To7, the_format_6_example_opens_free_and_saves_as_format_7) {
  LoadResult r = loadProject(test::readTestFile("example-v6.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::tiltDocument());
  const std::string saved = saveProject(r.value());
  EXPECT_EQ(saved.substr(0, 35), test::currentHeader());
  EXPECT_EQ(saved.find("\"limits\":{\"on\""), std::string::npos);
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
