// The step from format 1 (a sketch layer only) to format 2 (models, scene, timeline), on the
// JSON tree and through loadProject with the checked-in format-1 files.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

const io::MigrationStep& oneToTwo() { return io::projectMigrations().steps.at(0); }
// The real step alone, so what it writes is seen before later steps build on it.
io::Migrations oneToTwoOnly() { return {1, {oneToTwo()}}; }
}  // namespace

TEST(Migration1To2, is_the_first_step_of_the_real_table) {
  ASSERT_GE(io::projectMigrations().steps.size(), 1u);
  EXPECT_EQ(io::projectMigrations().oldest, 1);
  EXPECT_EQ(oneToTwo().from, 1);
}

TEST(Migration1To2, adds_empty_models_a_default_scene_and_a_24_fps_timeline) {
  json p = json::parse(R"({"format":"inkbetween","version":1,"name":"n","strokes":[]})");
  ASSERT_TRUE(io::migrate(p, 1, oneToTwoOnly()).ok);
  EXPECT_EQ(p["version"], 2);
  EXPECT_EQ(p["models"], json::array());
  EXPECT_EQ(p["scene"]["instances"], json::array());
  EXPECT_EQ(p["scene"]["camera"]["position"], json({0, 0, -1000}));
  EXPECT_EQ(p["scene"]["camera"]["zoom"], 1);
  EXPECT_EQ(p["timeline"]["fps"], 24);
  EXPECT_EQ(p["timeline"]["frameCount"], 48);
  EXPECT_EQ(p["timeline"]["tracks"], json::array());
  EXPECT_EQ(p["name"], "n");
}

TEST(Migration1To2, fields_a_format_1_reader_ignored_keep_meaning_nothing) {
  // A format-1 file written by some other tool may carry names that format 2 gives a meaning;
  // in format 1 they were unknown fields, so they must not suddenly hide strokes or add models.
  json p = json::parse(R"({"format":"inkbetween","version":1,"models":[{"id":"m1"}],"timeline":{"fps":7},
    "strokes":[{"id":"s1","visible":false,"path":{"points":[0,0],"widths":[1],"alphas":[1]}}]})");
  ASSERT_TRUE(io::migrate(p, 1, oneToTwoOnly()).ok);
  EXPECT_FALSE(p["strokes"][0].contains("visible"));
  EXPECT_EQ(p["models"], json::array());
  EXPECT_EQ(p["timeline"]["fps"], 24);
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_TRUE(r.document.strokes[0].visible);
}

TEST(Migration1To2, the_format_1_example_loads_with_its_strokes_and_the_defaults) {
  LoadResult r = loadProject(test::readTestFile("example.inkbetween.json"));
  ASSERT_TRUE(r.ok) << r.error;
  const Document& d = r.document;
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
  ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
  EXPECT_EQ(a.document, b.document);
}

TEST(Migration1To2, the_public_example_opens) {
  std::string text = test::readTestFile("../../../public/examples/bouncing-ball.inkbetween.json");
  ASSERT_FALSE(text.empty());
  LoadResult r = loadProject(text);
  EXPECT_TRUE(r.ok) << r.error;
  EXPECT_FALSE(r.document.strokes.empty());
}

}  // namespace ink
