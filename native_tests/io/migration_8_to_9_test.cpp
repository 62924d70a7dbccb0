// The step from format 8 to format 9 (facial emotion channels, emotion groups, generated marks),
// alone and through loadProject with the checked-in format-8 example; a format-8 file holding the
// names format 9 gave a meaning to opens with every channel the whole model's.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "face_fixtures.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"
#include "tree_fixtures.hpp"

namespace ink {

namespace {
// The v9 fixture written as format 8: "parts" of a channel, "generated" of an extreme and
// "emotionGroups" of a model were unknown fields there, so they mean nothing.
std::string format8WithLaterNames() {
  std::string text = saveProject(test::formatNineDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":8");  // the current version, two digits
  return text;
}

void expectNoFaces(const Document& d) {
  for (const DocumentModel& m : d.models) {
    EXPECT_TRUE(m.emotionGroups.empty()) << m.id;
    for (const Channel& c : m.channels) EXPECT_TRUE(c.partIds.empty()) << m.id << " " << c.id;
    for (const Extreme& e : m.extremes) EXPECT_FALSE(e.generated.has_value()) << m.id << " " << e.id;
  }
}

const bool registeredFormat8 = test::registerMigrationCase({8, format8WithLaterNames(), expectNoFaces});
}  // namespace

TEST(Migration8To9, is_the_eighth_step_of_the_real_table_and_reaches_format_9) {
  ASSERT_GE(io::projectMigrations().steps.size(), 8u);
  EXPECT_EQ(io::projectMigrations().steps[7].from, 8);
  EXPECT_GE(kFormatVersion, 9);
  EXPECT_TRUE(registeredFormat8);
}

TEST(Migration8To9, a_format_8_file_with_face_fields_opens_with_model_wide_channels) {
  LoadResult r = loadProject(format8WithLaterNames());
  ASSERT_TRUE(r.ok()) << r.error();
  expectNoFaces(r.value());
  // The face stays a model with its channels (0..100, as a format-8 reader saw them) and extremes.
  const DocumentModel& face = r.value().models.back();
  EXPECT_EQ(face.id, "m960");
  ASSERT_EQ(face.channels.size(), 4u);
  EXPECT_EQ(face.channels[2].max, 100);
  EXPECT_EQ(face.extremes.size(), test::faceModel().extremes.size());
}

TEST(Migration8To9, the_format_8_example_loads_unchanged) {
  LoadResult r = loadProject(test::readTestFile("example-v8.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatEightDocument());
  expectNoFaces(r.value());
}

TEST(Migration8To9, a_newer_file_is_still_refused) {
  std::string text = saveProject(test::formatNineDocument());
  text.replace(text.find("\"version\":"), 12, "\"version\":12");
  LoadResult r = loadProject(text);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "version: file is from a newer Inkbetween (format 12); this version reads up to 11");
}

}  // namespace ink
