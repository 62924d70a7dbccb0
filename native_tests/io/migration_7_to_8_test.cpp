// The step from format 7 to format 8 (trees: tree models and the tree repository), alone and
// through loadProject with the checked-in format-7 example; a format-7 file holding the names
// format 8 gave a meaning to grows no tree.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"
#include "motion_path_fixtures.hpp"
#include "tree_fixtures.hpp"

namespace ink {

namespace {
// The v8 fixture written as format 7: its "tree" and "treeRole" were unknown fields of a model
// there, and a tree:* track named no property (so none existed); here only the fields stay.
std::string format7WithLaterNames() {
  Document d = test::formatEightDocument();
  std::erase_if(d.timeline.tracks, [](const Track& t) { return t.target.property.starts_with("tree:"); });
  std::erase_if(d.scene.instances, [](const Instance& i) { return i.modelId == "m900"; });
  std::string text = saveProject(d);
  text.replace(text.find("\"version\":"), 12, "\"version\":7");  // the current version, two digits
  return text;
}

void expectNoTrees(const Document& d) {
  for (const DocumentModel& m : d.models) {
    EXPECT_FALSE(m.tree.isTree) << m.id;
    EXPECT_EQ(m.tree, TreeSpec{}) << m.id;
    EXPECT_EQ(m.treeRole, TreeRole::None) << m.id;
  }
}

const bool registeredFormat7 = test::registerMigrationCase({7, format7WithLaterNames(), expectNoTrees});
}  // namespace

TEST(Migration7To8, is_the_seventh_step_of_the_real_table_and_reaches_format_8) {
  ASSERT_GE(io::projectMigrations().steps.size(), 7u);
  EXPECT_EQ(io::projectMigrations().steps[6].from, 7);
  EXPECT_GE(kFormatVersion, 8);
  EXPECT_TRUE(registeredFormat7);
}

TEST(Migration7To8, a_format_7_file_with_tree_fields_opens_without_trees) {
  LoadResult r = loadProject(format7WithLaterNames());
  ASSERT_TRUE(r.ok()) << r.error();
  expectNoTrees(r.value());
  // The tree model stays a model (without extremes), as a format-7 reader saw it.
  EXPECT_EQ(r.value().models.back().id, "m900");
}

TEST(Migration7To8, the_format_7_example_loads_unchanged) {
  LoadResult r = loadProject(test::readTestFile("example-v7.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatSevenDocument());
  expectNoTrees(r.value());
}

TEST(Migration7To8, a_newer_file_is_still_refused) {
  std::string text = saveProject(test::formatEightDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":12");
  LoadResult r = loadProject(text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "version: file is from a newer Inkbetween (format 12); this version reads up to 11");
}

}  // namespace ink
