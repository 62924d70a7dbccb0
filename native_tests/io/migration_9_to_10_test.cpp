// The step from format 9 to format 10 (gaseous phenomena), alone and through loadProject with the
// checked-in format-9 example; a format-9 file holding "gas" opens with that model an ordinary
// model, whatever "gas" holds.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "face_fixtures.hpp"
#include "gas_fixtures.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"

namespace ink {

namespace {
// The v10 fixture written as format 9: "gas" of a model was an unknown field there, so it
// means nothing (here even one a format-10 reader refuses: a rate of 5000).
std::string format9WithLaterNames() {
  std::string text = saveProject(test::formatTenDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":9");
  const std::size_t rate = text.find("\"rate\":");
  text.replace(rate, 11, "\"rate\":5000");
  return text;
}

void expectNoPhenomena(const Document& d) {
  for (const DocumentModel& m : d.models) EXPECT_EQ(m.gas, GasSpec{}) << m.id;
}

const bool registeredFormat9 = test::registerMigrationCase({9, format9WithLaterNames(), expectNoPhenomena});
}  // namespace

TEST(Migration9To10, is_the_ninth_step_of_the_real_table_and_reaches_format_10) {
  ASSERT_GE(io::projectMigrations().steps.size(), 9u);
  EXPECT_EQ(io::projectMigrations().steps[8].from, 9);
  EXPECT_GE(kFormatVersion, 10);
  EXPECT_TRUE(registeredFormat9);
}

TEST(Migration9To10, a_format_9_file_with_gas_opens_with_an_ordinary_model) {
  const std::string text = format9WithLaterNames();
  ASSERT_NE(text.find("\"rate\":5000"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  expectNoPhenomena(r.value());
  // The would-be phenomenon stays a model with its parts, channels and extremes (drawn now).
  const DocumentModel& m = r.value().models.back();
  EXPECT_EQ(m.id, "m980");
  EXPECT_EQ(m.parts.size(), 3u);
  EXPECT_EQ(m.extremes.size(), 2u);
  // Marked format 10, the same text means a phenomenon, and its bad rate is refused.
  std::string ten = text;
  ten.replace(ten.find("\"version\":9"), 11, "\"version\":10");
  LoadResult refused = loadProject(ten);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "models[6].gas.rate: 5000 is outside 0..1000 (a format-10 file)");
}

TEST(Migration9To10, the_format_9_example_loads_unchanged) {
  LoadResult r = loadProject(test::readTestFile("example-v9.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatNineDocument());
  expectNoPhenomena(r.value());
}

TEST(Migration9To10, a_newer_file_is_still_refused) {
  std::string text = saveProject(test::formatTenDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":12");
  LoadResult r = loadProject(text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "version: file is from a newer Inkbetween (format 12); this version reads up to 11");
}

}  // namespace ink
