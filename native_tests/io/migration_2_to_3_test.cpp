// The step from format 2 (models, scene, timeline) to format 3 (brushes, tips, point groups,
// deformation settings), alone (throughStep) and through loadProject with the checked-in
// format-2 example.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"

namespace ink {

namespace {
// In format 2 these names were unknown fields: they must not turn a drawing into paint, pose
// groups or add tips when the file is opened as format 3.
const char* kFormat2WithLaterNames = R"({"format":"inkbetween","version":2,
  "strokes":[{"id":"s1","flow":[0.5],"style":{"brush":{"kind":"air"}},"path":{"points":[0,0],"widths":[1],"alphas":[1]}}],
  "groups":[{"id":"g1","spans":[{"curve":"s1","from":0,"to":1}]}],
  "tips":[{"id":"t1","png":"!!"}],
  "deform":{"cellsX":0},
  "models":[{"id":"m2","groups":[{"id":"g3","parent":"g3"}],
    "channels":[{"id":"yaw","kind":"yaw","min":0,"max":360,"default":0},{"id":"pitch","kind":"pitch","min":-90,"max":90,"default":0}],
    "extremes":[{"id":"e4","coords":[0,0],"curves":[{"id":"s5","flow":[2],"style":{"brush":{"kind":"oil"}},"path":{"points":[0,0],"widths":[1],"alphas":[1]}}]}]}],
  "scene":{"instances":[{"id":"i6","model":"m2","groupAngles":{"g9":1e3}}]}})";

void expectNothingOfFormat3(const Document& d) {
  EXPECT_EQ(d.strokes[0].style.brush, BrushStyle{});
  EXPECT_TRUE(d.strokes[0].flow.empty());
  EXPECT_TRUE(d.groups.empty());
  EXPECT_TRUE(d.tips.empty());
  EXPECT_EQ(d.deform, (DeformSettings{8, 8, 8, true, 80}));
  ASSERT_EQ(d.models.size(), 1u);
  EXPECT_TRUE(d.models[0].groups.empty());
  EXPECT_EQ(d.models[0].extremes[0].curves[0].style.brush, BrushStyle{});
  EXPECT_TRUE(d.models[0].extremes[0].curves[0].flow.empty());
  EXPECT_TRUE(io::fieldsOf(d.scene.instances[0]).groupAngles.empty());
}

const bool registeredFormat2 = test::registerMigrationCase({2, kFormat2WithLaterNames, expectNothingOfFormat3});
}  // namespace

TEST(Migration2To3, is_the_second_step_of_the_real_table_and_reaches_format_3) {
  ASSERT_GE(io::projectMigrations().steps.size(), 2u);
  EXPECT_EQ(io::projectMigrations().steps[1].from, 2);
  EXPECT_TRUE(registeredFormat2);
}

TEST(Migration2To3, adds_no_groups_no_tips_and_the_default_deformation_settings) {
  // The values are spelt out in the step: a document whose own values differ gets them.
  Document d;
  d.deform = {3, 4, 5, false, 6};
  d.groups.push_back({});
  Stroke s;
  s.style.brush.kind = BrushKind::Air;
  s.flow = {0.5f};
  d.strokes.push_back(s);
  ASSERT_TRUE(io::projectMigrations().steps[1].fill(d).ok());
  EXPECT_EQ(d.deform, (DeformSettings{8, 8, 8, true, 80}));
  EXPECT_TRUE(d.groups.empty());
  EXPECT_EQ(d.strokes[0].style.brush, BrushStyle{});
  EXPECT_TRUE(d.strokes[0].flow.empty());
  // Today they are also the struct's defaults, which is what a missing field means.
  EXPECT_EQ(d.deform, DeformSettings{});
}

TEST(Migration2To3, fields_a_format_2_reader_ignored_keep_meaning_nothing) {
  LoadResult r = loadProject(kFormat2WithLaterNames);
  ASSERT_TRUE(r.ok()) << r.error();
  expectNothingOfFormat3(r.value());
  std::string v3 = kFormat2WithLaterNames;
  v3.replace(v3.find("\"version\":2"), 11, "\"version\":3");
  EXPECT_FALSE(loadProject(v3).ok());
}

TEST(Migration2To3, the_format_2_example_loads_to_the_document_it_was_written_from) {
  LoadResult r = loadProject(test::readTestFile("example-v2.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::modelDocument());
}

TEST(Migration2To3, a_format_2_file_reads_as_the_same_text_marked_format_3) {
  std::string v2 = test::readTestFile("example-v2.inkbetween.json");
  std::string v3 = v2;
  v3.replace(v3.find("\"version\":2"), 11, "\"version\":3");
  LoadResult a = loadProject(v2), b = loadProject(v3);
  ASSERT_TRUE(a.ok() && b.ok()) << a.error() << b.error();
  EXPECT_EQ(a.value(), b.value());
}

TEST(Migration2To3, errors_in_a_format_2_file_name_its_version) {
  std::string v2 = test::readTestFile("example-v2.inkbetween.json");
  v2.replace(v2.find("\"fps\":25"), 8, "\"fps\":60");
  LoadResult r = loadProject(v2);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "timeline.fps: expected 12, 24, 25 or 30 frames per second, got 60 (a format-2 file)");
}

TEST(Migration2To3, a_group_track_in_a_format_2_file_is_refused_as_format_2_refused_it) {
  // Format 2 knew no group tracks; the groups a format-2 file may hold mean nothing, so the
  // track names a group the model does not have.
  std::string v2 = R"({"format":"inkbetween","version":2,"strokes":[],
    "models":[{"id":"m2","groups":[{"id":"g3","spans":[]}],
      "channels":[{"id":"yaw","kind":"yaw","min":0,"max":360,"default":0},{"id":"pitch","kind":"pitch","min":-90,"max":90,"default":0}]}],
    "scene":{"instances":[{"id":"i6","model":"m2"}]},
    "timeline":{"tracks":[{"object":"i6","property":"group:g3","keys":[]}]}})";
  LoadResult r = loadProject(v2);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "timeline.tracks[0].property: no group \"g3\" in model \"m2\" of instance \"i6\" (a format-2 file)");
}

TEST(Migration2To3, saving_a_format_2_file_writes_the_current_format_with_the_same_strokes) {
  std::string v2 = test::readTestFile("example-v2.inkbetween.json");
  LoadResult r = loadProject(v2);
  ASSERT_TRUE(r.ok()) << r.error();
  std::string v3 = saveProject(r.value());
  EXPECT_EQ(v3.rfind(R"({"format":"inkbetween","version":)" + std::to_string(kFormatVersion) + ",", 0), 0u) << v3.substr(0, 40);
  // Solid-line strokes are written exactly as format 2 wrote them: no brush, no flow.
  auto strokes = [](const std::string& t) { return t.substr(t.find("\"strokes\""), t.find("\n]") - t.find("\"strokes\"")); };
  EXPECT_EQ(strokes(v3), strokes(v2));
}

}  // namespace ink
