// The step from format 2 (models, scene, timeline) to format 3 (brushes, tips, point groups,
// deformation settings), on the JSON tree and through loadProject with the checked-in format-2
// example.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

namespace {
using nlohmann::json;

const io::MigrationStep& twoToThree() { return io::projectMigrations().steps.at(1); }
io::Migrations twoToThreeOnly() { return {2, {twoToThree()}}; }
}  // namespace

TEST(Migration2To3, is_the_second_step_of_the_real_table_and_reaches_format_3) {
  ASSERT_GE(io::projectMigrations().steps.size(), 2u);
  EXPECT_EQ(twoToThree().from, 2);
  EXPECT_EQ(twoToThreeOnly().current(), 3);
}

TEST(Migration2To3, adds_no_groups_no_tips_and_the_default_deformation_settings) {
  json p = json::parse(R"({"format":"inkbetween","version":2,"strokes":[],
    "models":[{"id":"m1","channels":[]}]})");
  ASSERT_TRUE(io::migrate(p, 2, twoToThreeOnly()).ok);
  EXPECT_EQ(p["version"], 3);
  EXPECT_EQ(p["groups"], json::array());
  EXPECT_EQ(p["tips"], json::array());
  EXPECT_EQ(p["models"][0]["groups"], json::array());
  EXPECT_EQ(p["deform"], json::parse(R"({"cellsX":8,"cellsY":8,"segments":8,"local":true,"reach":80})"));
  // The values are spelt out in the step; today they are also the struct's defaults.
  json empty = json::parse(R"({"format":"inkbetween","version":2,"strokes":[]})");
  LoadResult r = loadProject(empty.dump());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.document.deform, DeformSettings{});
}

TEST(Migration2To3, fields_a_format_2_reader_ignored_keep_meaning_nothing) {
  // In format 2 these names were unknown fields: they must not turn a drawing into paint, pose
  // groups or add tips when the file is opened as format 3.
  json p = json::parse(R"({"format":"inkbetween","version":2,
    "strokes":[{"id":"s1","flow":[0.5],"style":{"brush":{"kind":"air"}},"path":{"points":[0,0],"widths":[1],"alphas":[1]}}],
    "groups":[{"id":"g1","spans":[{"curve":"s1","from":0,"to":1}]}],
    "tips":[{"id":"t1","png":"!!"}],
    "deform":{"cellsX":0},
    "models":[{"id":"m2","groups":[{"id":"g3","parent":"g3"}],
      "channels":[{"id":"yaw","kind":"yaw","min":0,"max":360,"default":0},{"id":"pitch","kind":"pitch","min":-90,"max":90,"default":0}],
      "extremes":[{"id":"e4","coords":[0,0],"curves":[{"id":"s5","flow":[2],"style":{"brush":{"kind":"oil"}},"path":{"points":[0,0],"widths":[1],"alphas":[1]}}]}]}],
    "scene":{"instances":[{"id":"i6","model":"m2","groupAngles":{"g9":1e3}}]}})");
  ASSERT_TRUE(io::migrate(p, 2, twoToThreeOnly()).ok);
  EXPECT_FALSE(p["strokes"][0].contains("flow"));
  EXPECT_FALSE(p["strokes"][0]["style"].contains("brush"));
  EXPECT_FALSE(p["models"][0]["extremes"][0]["curves"][0].contains("flow"));
  EXPECT_FALSE(p["scene"]["instances"][0].contains("groupAngles"));
  LoadResult r = loadProject(p.dump());
  ASSERT_TRUE(r.ok) << r.error;
  const Document& d = r.document;
  EXPECT_EQ(d.strokes[0].style.brush, BrushStyle{});
  EXPECT_TRUE(d.strokes[0].flow.empty());
  EXPECT_TRUE(d.groups.empty());
  EXPECT_TRUE(d.tips.empty());
  EXPECT_EQ(d.deform, DeformSettings{});
  EXPECT_TRUE(d.models[0].groups.empty());
  EXPECT_EQ(d.models[0].extremes[0].curves[0].style.brush, BrushStyle{});
  EXPECT_TRUE(io::fieldsOf(d.scene.instances[0]).groupAngles.empty());
}

TEST(Migration2To3, the_format_2_example_loads_to_the_document_it_was_written_from) {
  LoadResult r = loadProject(test::readTestFile("example-v2.inkbetween.json"));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.document, test::modelDocument());
}

TEST(Migration2To3, a_format_2_file_reads_as_the_same_text_marked_format_3) {
  std::string v2 = test::readTestFile("example-v2.inkbetween.json");
  std::string v3 = v2;
  v3.replace(v3.find("\"version\":2"), 11, "\"version\":3");
  LoadResult a = loadProject(v2), b = loadProject(v3);
  ASSERT_TRUE(a.ok && b.ok) << a.error << b.error;
  EXPECT_EQ(a.document, b.document);
}

TEST(Migration2To3, errors_in_a_format_2_file_say_it_was_migrated) {
  std::string v2 = test::readTestFile("example-v2.inkbetween.json");
  v2.replace(v2.find("\"fps\":25"), 8, "\"fps\":60");
  LoadResult r = loadProject(v2);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "timeline.fps: expected 12, 24, 25 or 30 frames per second, got 60 (after migrating from format 2)");
}

TEST(Migration2To3, saving_a_format_2_file_writes_the_current_format_with_the_same_strokes) {
  std::string v2 = test::readTestFile("example-v2.inkbetween.json");
  LoadResult r = loadProject(v2);
  ASSERT_TRUE(r.ok) << r.error;
  std::string v3 = saveProject(r.document);
  EXPECT_EQ(v3.substr(0, 35), R"({"format":"inkbetween","version":)" + std::to_string(kFormatVersion) + ",");
  // Solid-line strokes are written exactly as format 2 wrote them: no brush, no flow.
  auto strokes = [](const std::string& t) { return t.substr(t.find("\"strokes\""), t.find("\n]") - t.find("\"strokes\"")); };
  EXPECT_EQ(strokes(v3), strokes(v2));
}

}  // namespace ink
