// The step from format 10 to format 11 (approximate 3D models), alone and through loadProject
// with the checked-in format-10 example; a format-10 file holding "approx" opens with that model
// an ordinary model without objects, whatever "approx" holds.
#include <gtest/gtest.h>

#include "approx_fixtures.hpp"
#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "gas_fixtures.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"

namespace ink {

namespace {
// The v11 fixture written as format 10: "approx" of a model was an unknown field there, so it
// means nothing (here even one a format-11 reader refuses: a depth of 9).
std::string format10WithLaterNames() {
  std::string text = saveProject(test::formatElevenDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":10");
  const std::size_t depth = text.find("\"depth\":1,");
  text.replace(depth, 10, "\"depth\":9,");
  return text;
}

void expectNoObjects(const Document& d) {
  for (const DocumentModel& m : d.models) EXPECT_TRUE(m.approx == ApproxSpec{}) << m.id;
}

const bool registeredFormat10 = test::registerMigrationCase({10, format10WithLaterNames(), expectNoObjects});
}  // namespace

TEST(Migration10To11, is_the_tenth_step_of_the_real_table_and_reaches_format_11) {
  ASSERT_GE(io::projectMigrations().steps.size(), 10u);
  EXPECT_EQ(io::projectMigrations().steps[9].from, 10);
  EXPECT_EQ(kFormatVersion, 11);
  EXPECT_TRUE(registeredFormat10);
}

TEST(Migration10To11, a_format_10_file_with_approx_opens_with_an_ordinary_model) {
  const std::string text = format10WithLaterNames();
  ASSERT_NE(text.find("\"depth\":9,"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  expectNoObjects(r.value());
  // The model keeps its parts, channels and extremes (its curves are drawings now).
  const DocumentModel& m = r.value().models.back();
  EXPECT_EQ(m.id, "m1000");
  EXPECT_EQ(m.extremes.size(), 2u);
  // Marked format 11, the same text means objects, and the bad depth is refused.
  std::string eleven = text;
  eleven.replace(eleven.find("\"version\":10"), 12, "\"version\":11");
  LoadResult refused = loadProject(eleven);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "models[7].approx.objects[0].depth: 9 is outside 0.05..4");
}

TEST(Migration10To11, the_format_10_example_loads_unchanged) {
  LoadResult r = loadProject(test::readTestFile("example-v10.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatTenDocument());
  expectNoObjects(r.value());
}

TEST(Migration10To11, a_newer_file_is_still_refused) {
  std::string text = saveProject(test::formatElevenDocument());
  text.replace(text.find("\"version\":11"), 12, "\"version\":12");
  LoadResult r = loadProject(text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "version: file is from a newer Inkbetween (format 12); this version reads up to 11");
}

}  // namespace ink
