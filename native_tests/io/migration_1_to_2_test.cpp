// The step from format 1 (a sketch layer only) to format 2 (models, scene, timeline), alone
// (throughStep) and through loadProject with the checked-in format-1 files.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"

namespace ink {

namespace {
// A format-1 file written by some other tool may carry names that format 2 gives a meaning;
// in format 1 they were unknown fields, so they must not suddenly hide strokes or add models.
const char* kFormat1WithLaterNames = R"({"format":"inkbetween","version":1,"name":"n",
  "models":[{"id":"m1"}],"scene":{"camera":{"zoom":"far"}},"timeline":{"fps":7},"models":7,
  "strokes":[{"id":"s1","visible":false,"visible":3,"path":{"points":[0,0],"widths":[1],"alphas":[1]}}]})";

void expectTheStepsValues(const Document& d) {
  EXPECT_TRUE(d.models.empty());
  EXPECT_TRUE(d.scene.instances.empty());
  EXPECT_EQ(d.scene.camera.position, glm::dvec3(0, 0, -1000));
  EXPECT_EQ(d.scene.camera.orientation, (Orientation{0, 0, 0}));
  EXPECT_EQ(d.scene.camera.zoom, 1.0);
  EXPECT_EQ(d.timeline.fps, 24);
  EXPECT_EQ(d.timeline.frameCount, 48);
  EXPECT_TRUE(d.timeline.tracks.empty());
}

const bool registeredFormat1 = test::registerMigrationCase({1, kFormat1WithLaterNames, [](const Document& d) {
                                                       expectTheStepsValues(d);
                                                       ASSERT_EQ(d.strokes.size(), 1u);
                                                       EXPECT_TRUE(d.strokes[0].visible);
                                                       EXPECT_EQ(d.name, "n");
                                                     }});
}  // namespace

TEST(Migration1To2, is_the_first_step_of_the_real_table) {
  ASSERT_GE(io::projectMigrations().steps.size(), 1u);
  EXPECT_EQ(io::projectMigrations().oldest, 1);
  EXPECT_EQ(io::projectMigrations().steps[0].from, 1);
  EXPECT_TRUE(registeredFormat1);
}

TEST(Migration1To2, adds_empty_models_a_default_scene_and_a_24_fps_timeline) {
  // The values are spelt out in the step: a document whose own values differ gets them.
  Document d;
  d.scene.camera.zoom = 3;
  d.timeline.fps = 30;
  d.models.push_back(makeModel("m1", "x"));
  ASSERT_TRUE(io::projectMigrations().steps[0].fill(d).ok());
  expectTheStepsValues(d);
}

TEST(Migration1To2, fields_a_format_1_reader_ignored_keep_meaning_nothing) {
  Result<Document> alone = test::throughStep(1, kFormat1WithLaterNames);
  ASSERT_TRUE(alone.ok()) << alone.error();
  LoadResult r = loadProject(kFormat1WithLaterNames);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.value().strokes[0].visible);
  EXPECT_TRUE(r.value().models.empty());
  EXPECT_EQ(r.value().timeline.fps, 24);
  // Marked format 2, the same text is read for what those names mean there.
  std::string v2 = kFormat1WithLaterNames;
  v2.replace(v2.find("\"version\":1"), 11, "\"version\":2");
  EXPECT_FALSE(loadProject(v2).ok());
}

TEST(Migration1To2, the_format_1_example_loads_with_its_strokes_and_the_defaults) {
  LoadResult r = loadProject(test::readTestFile("example.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  const Document& d = r.value();
  ASSERT_EQ(d.strokes.size(), 2u);
  EXPECT_TRUE(d.models.empty());
  EXPECT_EQ(d.scene, Scene{});
  EXPECT_EQ(d.timeline.fps, 24);
  EXPECT_TRUE(d.timeline.tracks.empty());
  for (const Stroke& s : d.strokes) EXPECT_TRUE(s.visible);
}

TEST(Migration1To2, a_format_1_file_reads_the_same_strokes_as_the_same_text_marked_format_2) {
  std::string v1 = test::readTestFile("example.inkbetween.json");
  std::string v2 = v1;
  v2.replace(v2.find("\"version\":1"), 11, "\"version\":2");
  LoadResult a = loadProject(v1), b = loadProject(v2);
  ASSERT_TRUE(a.ok() && b.ok()) << a.error() << b.error();
  EXPECT_EQ(a.value(), b.value());
}

// The bouncing ball as it shipped in format 1 (its key poses on the sketch layer), kept here now
// that the example is a scene in the current format.
TEST(Migration1To2, the_first_public_example_opens) {
  std::string text = test::readTestFile("bouncing-ball-v1.inkbetween.json");
  ASSERT_FALSE(text.empty());
  LoadResult r = loadProject(text);
  EXPECT_TRUE(r.ok()) << r.error();
  EXPECT_FALSE(r.value().strokes.empty());
}

}  // namespace ink
