// The migration mechanism, with test-local tables. The real steps have their own tests
// (format 1 -> 2: migration_1_to_2_test.cpp).
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"

namespace ink {

namespace {
using nlohmann::json;

// Three toy steps from version 1 to 4, each recording that it ran.
io::Migrations toyTable() {
  auto step = [](int from) {
    return io::MigrationStep{from, "step " + std::to_string(from), [from](json& p) {
                               if (p.value("version", -1) != from) return std::string("ran out of order");
                               p["log"].push_back(from);
                               return std::string();
                             }};
  };
  return {1, {step(1), step(2), step(3)}};
}

// A made-up early draft, "format 0": strokes had flat "points"/"widths"/"alphas" beside the id
// instead of a "path" object. Its step moves them into "path"; the real steps follow.
io::Migrations draftTable() {
  io::MigrationStep pathObject{0, "stroke geometry moves into \"path\"", [](json& p) {
                                 auto strokes = p.find("strokes");
                                 if (strokes == p.end() || !strokes->is_array()) return std::string("strokes: expected an array");
                                 for (json& s : *strokes) {
                                   if (!s.is_object()) return std::string("strokes: expected objects");
                                   json path = json::object();
                                   for (const char* key : {"points", "widths", "alphas"}) {
                                     if (auto f = s.find(key); f != s.end()) {
                                       path[key] = *f;
                                       s.erase(key);
                                     }
                                   }
                                   s["path"] = path;
                                 }
                                 return std::string();
                               }};
  io::Migrations table{0, {pathObject}};
  for (const io::MigrationStep& step : io::projectMigrations().steps) table.steps.push_back(step);
  return table;
}

const char* kDraft = R"({"format":"inkbetween","version":0,"name":"draft",
  "strokes":[{"id":"s1","points":[0,0,1,1,2,2,3,3],"widths":[1,2,3,4],"alphas":[1,1,1,1]}]})";
}  // namespace

TEST(Migrations, steps_run_once_each_in_order_and_set_the_version) {
  json p = {{"format", "inkbetween"}, {"version", 1}};
  io::MigrationResult r = io::migrate(p, 1, toyTable());
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(p["log"], json({1, 2, 3}));
  EXPECT_EQ(p["version"], 4);
}

TEST(Migrations, a_file_part_way_along_runs_only_the_remaining_steps) {
  json p = {{"version", 3}};
  ASSERT_TRUE(io::migrate(p, 3, toyTable()).ok);
  EXPECT_EQ(p["log"], json({3}));
  json current = {{"version", 4}};
  ASSERT_TRUE(io::migrate(current, 4, toyTable()).ok);
  EXPECT_FALSE(current.contains("log"));
}

TEST(Migrations, versions_outside_the_table_are_refused) {
  json p = json::object();
  EXPECT_FALSE(io::migrate(p, 0, toyTable()).ok);
  EXPECT_FALSE(io::migrate(p, 5, toyTable()).ok);
}

TEST(Migrations, a_failing_step_names_itself_and_its_reason) {
  io::Migrations table = toyTable();
  table.steps[1].apply = [](json&) { return std::string("no strokes here"); };
  json p = {{"version", 1}};
  io::MigrationResult r = io::migrate(p, 1, table);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "migrating format 2 to 3 (step 2): no strokes here");
}

TEST(Migrations, a_table_with_a_gap_is_refused) {
  io::Migrations table = toyTable();
  table.steps[1].from = 7;
  json p = {{"version", 1}};
  EXPECT_FALSE(io::migrate(p, 1, table).ok);
}

TEST(Migrations, the_real_table_reaches_the_current_version) {
  EXPECT_EQ(io::projectMigrations().current(), kFormatVersion);
  EXPECT_EQ(io::projectMigrations().oldest, 1);
}

TEST(Migrations, an_old_file_loads_through_its_steps) {
  io::Migrations table = draftTable();
  LoadOptions options;
  options.migrations = &table;
  LoadResult r = loadProject(kDraft, options);
  ASSERT_TRUE(r.ok) << r.error;
  ASSERT_EQ(r.document.strokes.size(), 1u);
  EXPECT_EQ(r.document.name, "draft");
  EXPECT_EQ(r.document.strokes[0].path.points.size(), 4u);
  EXPECT_EQ(r.document.strokes[0].path.widths[3], 4.0f);
}

TEST(Migrations, an_old_file_is_refused_without_a_step_for_it) {
  LoadResult r = loadProject(kDraft);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error, "version: format 0 is older than any this Inkbetween reads (oldest 1)");
}

TEST(Migrations, a_migrated_file_is_validated_like_a_current_one) {
  io::Migrations table = draftTable();
  LoadOptions options;
  options.migrations = &table;
  std::string bad = R"({"format":"inkbetween","version":0,"strokes":[{"id":"s1","points":[0,0,1,1],"widths":[1,1],"alphas":[1,1]}]})";
  LoadResult r = loadProject(bad, options);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.error.substr(0, 23), "strokes[0].path.points:") << r.error;
  EXPECT_NE(r.error.find("after migrating from format 0"), std::string::npos) << r.error;
}

TEST(Migrations, an_old_file_is_checked_for_hostile_nesting_before_it_becomes_a_tree) {
  io::Migrations table = draftTable();
  LoadOptions options;
  options.migrations = &table;
  std::string deep = R"({"format":"inkbetween","version":0,"strokes":[],"x":)" +
                     std::string(100'000, '[') + std::string(100'000, ']') + "}";
  LoadResult r = loadProject(deep, options);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("nesting deeper than 64 levels"), std::string::npos) << r.error;
  std::string truncated = std::string(kDraft).substr(0, 80);
  LoadResult cut = loadProject(truncated, options);
  EXPECT_FALSE(cut.ok);
  EXPECT_NE(cut.error.find("malformed JSON at byte"), std::string::npos) << cut.error;
}

}  // namespace ink
