// The migration mechanism, with test-local tables, and the rule that every step of the real
// table is exercised by a case of its own (each step's file: migration_1_to_2_test.cpp, ...).
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "migration_cases.hpp"

namespace ink {

namespace {
using io::FormatField;

// Three toy steps from version 1 to 4, each recording in the name that it ran.
io::Migrations toyTable() {
  auto step = [](int from, io::FieldSet added) {
    return io::MigrationStep{from, "step " + std::to_string(from), added, [from](Document& d) -> Result<> {
                               d.name += std::to_string(from);
                               return {};
                             }};
  };
  return {1, {step(1, {FormatField::Models}), step(2, {FormatField::Tips, FormatField::StrokeFlow}), step(3, {})}};
}

// A made-up early draft, "format 0", which saved half of every width. Its step doubles them
// (a change of meaning at the level of the records); the real steps follow.
io::Migrations draftTable() {
  io::MigrationStep halfWidths{0, "widths are full widths", {}, [](Document& d) -> Result<> {
                                 for (Stroke& s : d.strokes)
                                   for (float& w : s.path.widths) w *= 2;
                                 return {};
                               }};
  io::Migrations table{0, {halfWidths}};
  for (const io::MigrationStep& step : io::projectMigrations().steps) table.steps.push_back(step);
  return table;
}

LoadOptions with(const io::Migrations& table) {
  LoadOptions options;
  options.migrations = &table;
  return options;
}

const char* kDraft = R"({"format":"inkbetween","version":0,"name":"draft",
  "strokes":[{"id":"s1","path":{"points":[0,0,1,1,2,2,3,3],"widths":[1,2,3,4],"alphas":[1,1,1,1]}}]})";
}  // namespace

TEST(Migrations, steps_run_once_each_in_order) {
  Document d;
  d.name = "";
  ASSERT_TRUE(io::migrate(d, 1, toyTable()).ok());
  EXPECT_EQ(d.name, "123");
}

TEST(Migrations, a_file_part_way_along_runs_only_the_remaining_steps) {
  Document d;
  d.name = "";
  ASSERT_TRUE(io::migrate(d, 3, toyTable()).ok());
  EXPECT_EQ(d.name, "3");
  Document current;
  current.name = "";
  ASSERT_TRUE(io::migrate(current, 4, toyTable()).ok());
  EXPECT_EQ(current.name, "");
}

TEST(Migrations, versions_outside_the_table_are_refused) {
  Document d;
  EXPECT_EQ(io::migrate(d, 0, toyTable()).error(), "no migration from format 0 (this Inkbetween reads 1 to 4)");
  EXPECT_FALSE(io::migrate(d, 5, toyTable()).ok());
}

TEST(Migrations, a_failing_step_names_itself_and_its_reason) {
  io::Migrations table = toyTable();
  table.steps[1].fill = [](Document&) -> Result<> { return refuse("no strokes here"); };
  Document d;
  Result<> r = io::migrate(d, 1, table);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "migrating format 2 to 3 (step 2): no strokes here");
}

TEST(Migrations, a_table_with_a_gap_is_refused) {
  io::Migrations table = toyTable();
  table.steps[1].from = 7;
  Document d;
  EXPECT_FALSE(io::migrate(d, 1, table).ok());
}

TEST(Migrations, a_version_does_not_know_the_fields_of_every_later_step) {
  const io::Migrations table = toyTable();
  EXPECT_EQ(table.unknownIn(1), (io::FieldSet{FormatField::Models, FormatField::Tips, FormatField::StrokeFlow}));
  EXPECT_EQ(table.unknownIn(2), (io::FieldSet{FormatField::Tips, FormatField::StrokeFlow}));
  EXPECT_TRUE(table.unknownIn(3).empty());
  EXPECT_TRUE(table.unknownIn(4).empty());
  // In the real table format 1 knows none of the later fields, and the current format all.
  const io::Migrations& real = io::projectMigrations();
  for (FormatField f : {FormatField::Models, FormatField::StyleBrush, FormatField::ModelSkeleton})
    EXPECT_TRUE(real.unknownIn(1).has(f));
  EXPECT_TRUE(real.unknownIn(kFormatVersion).empty());
}

TEST(Migrations, the_real_table_reaches_the_current_version) {
  EXPECT_EQ(io::projectMigrations().current(), kFormatVersion);
  EXPECT_EQ(io::projectMigrations().oldest, 1);
}

TEST(Migrations, an_old_file_loads_through_its_steps) {
  io::Migrations table = draftTable();
  LoadResult r = loadProject(kDraft, with(table));
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().strokes.size(), 1u);
  EXPECT_EQ(r.value().name, "draft");
  EXPECT_EQ(r.value().strokes[0].path.widths[3], 8.0f);
  EXPECT_EQ(r.value().timeline.fps, 24);  // and through the real steps after it
}

TEST(Migrations, an_old_file_is_refused_without_a_step_for_it) {
  LoadResult r = loadProject(kDraft);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "version: format 0 is older than any this Inkbetween reads (oldest 1)");
}

TEST(Migrations, a_refusing_step_refuses_the_file_and_hands_back_nothing) {
  io::Migrations table = draftTable();
  table.steps[0].fill = [](Document& d) -> Result<> {
    d.strokes.clear();  // half done, then refused: the caller must not see it
    return refuse("widths cannot be doubled");
  };
  LoadResult r = loadProject(kDraft, with(table));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "version: cannot open format 0: migrating format 0 to 1 (widths are full widths): widths cannot be doubled");
}

TEST(Migrations, errors_in_an_old_file_name_its_path_and_its_version) {
  io::Migrations table = draftTable();
  std::string bad = R"({"format":"inkbetween","version":0,"strokes":[{"id":"s1","path":{"points":[0,0,1,1],"widths":[1,1],"alphas":[1,1]}}]})";
  LoadResult r = loadProject(bad, with(table));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "strokes[0].path.points: expected 3n+1 control points (x, y pairs), got 2 points (a format-0 file)");
}

TEST(Migrations, an_old_file_is_read_with_the_same_bounds) {
  io::Migrations table = draftTable();
  std::string deep = R"({"format":"inkbetween","version":0,"strokes":[],"x":)" +
                     std::string(100'000, '[') + std::string(100'000, ']') + "}";
  LoadResult r = loadProject(deep, with(table));
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("nesting deeper than 64 levels"), std::string::npos) << r.error();
  std::string truncated = std::string(kDraft).substr(0, 80);
  LoadResult cut = loadProject(truncated, with(table));
  EXPECT_FALSE(cut.ok());
  EXPECT_NE(cut.error().find("malformed JSON at byte"), std::string::npos) << cut.error();
  LoadOptions few = with(table);
  few.limits.maxStrokes = 0;
  EXPECT_EQ(loadProject(kDraft, few).error(), "strokes: more than 0 strokes (the limit) (a format-0 file)");
}

namespace {
// One test per step of the real table, made from the table: a step without a registered case
// (migration_<k>_to_<k+1>_test.cpp) fails here.
class MigrationSteps : public ::testing::TestWithParam<int> {};

std::vector<int> realSteps() {
  std::vector<int> out;
  for (const io::MigrationStep& s : io::projectMigrations().steps) out.push_back(s.from);
  return out;
}
}  // namespace

TEST_P(MigrationSteps, has_its_own_case_which_it_passes) {
  const int from = GetParam();
  const test::MigrationCase* c = test::migrationCase(from);
  ASSERT_NE(c, nullptr) << "the step from format " << from << " has no test: register one in migration_" << from
                        << "_to_" << from + 1 << "_test.cpp";
  Result<Document> migrated = test::throughStep(from, c->text);
  ASSERT_TRUE(migrated.ok()) << migrated.error();
  c->check(migrated.value());
}

INSTANTIATE_TEST_SUITE_P(RealTable, MigrationSteps, ::testing::ValuesIn(realSteps()),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "format_" + std::to_string(info.param) + "_to_" + std::to_string(info.param + 1);
                         });

}  // namespace ink
