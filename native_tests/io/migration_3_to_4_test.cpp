// The step from format 3 (brushes, tips, point groups, deformation settings) to format 4
// (skeletons, extremes drawn for bound parts, bone poses), alone (throughStep) and through
// loadProject with the checked-in format-3 example.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"

namespace ink {

namespace {
// In format 3 these names were unknown fields: opened as format 4 they must not rig a model,
// turn an extreme into one drawn for parts or pose an instance.
const char* kFormat3WithLaterNames = R"({"format":"inkbetween","version":3,"strokes":[],
  "models":[{"id":"m2","skeleton":{"bones":[{"id":"b1","parent":"b1"}]},
    "channels":[{"id":"yaw","kind":"yaw","min":0,"max":360,"default":0},{"id":"pitch","kind":"pitch","min":-90,"max":90,"default":0}],
    "extremes":[{"id":"e4","coords":[0,0],"partCoords":[{"part":"p9"}],"curves":[]}]}],
  "scene":{"instances":[{"id":"i6","model":"m2","bonePoses":[{"bone":"b7","yaw":"no"}]}]}})";

void expectUnrigged(const Document& d) {
  ASSERT_EQ(d.models.size(), 1u);
  EXPECT_TRUE(d.models[0].skeleton.empty());
  EXPECT_TRUE(d.models[0].extremes[0].partCoords.empty());
  EXPECT_TRUE(bonePosesOf(d.scene.instances[0]).empty());
}

const bool registeredFormat3 = test::registerMigrationCase({3, kFormat3WithLaterNames, expectUnrigged});
}  // namespace

TEST(Migration3To4, is_the_third_step_of_the_real_table_and_reaches_format_4) {
  ASSERT_GE(io::projectMigrations().steps.size(), 3u);
  EXPECT_EQ(io::projectMigrations().steps[2].from, 3);
  EXPECT_GE(kFormatVersion, 4);
  EXPECT_TRUE(registeredFormat3);
}

TEST(Migration3To4, adds_nothing_so_models_stay_unrigged) {
  Document d = test::levelThreeDocument();
  ASSERT_TRUE(io::projectMigrations().steps[2].fill(d).ok());
  EXPECT_EQ(d, test::levelThreeDocument());
}

TEST(Migration3To4, fields_a_format_3_reader_ignored_keep_meaning_nothing) {
  LoadResult r = loadProject(kFormat3WithLaterNames);
  ASSERT_TRUE(r.ok()) << r.error();
  expectUnrigged(r.value());
  std::string v4 = kFormat3WithLaterNames;
  v4.replace(v4.find("\"version\":3"), 11, "\"version\":4");
  EXPECT_FALSE(loadProject(v4).ok());
}

TEST(Migration3To4, the_format_3_example_loads_to_the_document_it_was_written_from) {
  std::string v3 = test::readTestFile("example-v3.inkbetween.json");
  ASSERT_NE(v3.find(R"("version":3,)"), std::string::npos);
  LoadResult r = loadProject(v3);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::withFlowAsTicks(test::levelThreeDocument()));  // and 5 -> 6 ran
}

TEST(Migration3To4, a_format_3_file_reads_as_the_same_text_marked_format_4) {
  std::string v3 = test::readTestFile("example-v3.inkbetween.json");
  std::string v4 = v3;
  v4.replace(v4.find("\"version\":3"), 11, "\"version\":4");
  LoadResult a = loadProject(v3), b = loadProject(v4);
  ASSERT_TRUE(a.ok() && b.ok()) << a.error() << b.error();
  EXPECT_EQ(a.value(), b.value());
  // Saving writes the current format: the version-4 text opens to the same document again.
  LoadResult again = loadProject(saveProject(a.value()));
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_EQ(again.value(), b.value());
}

TEST(Migration3To4, errors_in_a_format_3_file_name_its_version) {
  std::string v3 = test::readTestFile("example-v3.inkbetween.json");
  v3.replace(v3.find("\"fps\":25"), 8, "\"fps\":60");
  LoadResult r = loadProject(v3);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "timeline.fps: expected 12, 24, 25 or 30 frames per second, got 60 (a format-3 file)");
}

}  // namespace ink
