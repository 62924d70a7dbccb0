// Real files under native_tests/io/files/: what an animator might be sent, good and broken.
#include <sys/mman.h>

#include <cstdlib>
#include <fstream>

#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "motion_path_fixtures.hpp"
#include "skeleton_fixtures.hpp"
#include "face_fixtures.hpp"
#include "approx_fixtures.hpp"
#include "gas_fixtures.hpp"
#include "tree_fixtures.hpp"

namespace ink {

TEST(ExampleFiles, the_example_opens_with_what_it_shows) {
  LoadResult r = loadProject(test::readTestFile("example.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  const Document& d = r.value();
  EXPECT_EQ(d.name, "ball bounce, key 1");
  ASSERT_EQ(d.strokes.size(), 2u);
  const Stroke& pen = d.strokes[0];
  EXPECT_EQ(pen.path.segmentCount(), 1u);
  EXPECT_EQ(pen.samples.size(), 4u);
  EXPECT_EQ(pen.samples[1].x, 135.0);
  EXPECT_EQ(pen.samples[1].time, 8.333);
  EXPECT_EQ(pen.samples[1].tiltX, -12.0f);
  const Stroke& shape = d.strokes[1];
  EXPECT_EQ(shape.device, Device::Mouse);
  EXPECT_TRUE(shape.closed);
  ASSERT_TRUE(shape.style.fill.has_value());
  EXPECT_EQ(shape.style.fill->g, 0.85f);
  EXPECT_FALSE(shape.style.pressure.enabled);
  EXPECT_EQ(d.nextId, 3u);
}

TEST(ExampleFiles, the_format_11_example_is_what_saving_it_writes) {
  // INK_REBASELINE=1 rewrites the file from the fixture (after a deliberate format change).
  if (std::getenv("INK_REBASELINE"))
    std::ofstream(std::string(INK_SOURCE_DIR) + "/native_tests/io/files/example-v11.inkbetween.json", std::ios::binary)
        << saveProject(test::formatElevenDocument());
  std::string text = test::readTestFile("example-v11.inkbetween.json");
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(saveProject(r.value()), text);
  EXPECT_EQ(r.value(), test::formatElevenDocument());
}

TEST(ExampleFiles, the_format_10_example_loads_through_the_10_to_11_step) {
  // Written by format 10's writer and kept as it was (migration_10_to_11_test.cpp checks its content: no objects).
  std::string text = test::readTestFile("example-v10.inkbetween.json");
  ASSERT_NE(text.find(R"("version":10,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatTenDocument());
}

TEST(ExampleFiles, the_format_9_example_loads_through_the_9_to_10_step) {
  // Written by format 9's writer and kept as it was (migration_9_to_10_test.cpp checks its content: no phenomena).
  std::string text = test::readTestFile("example-v9.inkbetween.json");
  ASSERT_NE(text.find(R"("version":9,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatNineDocument());
}

TEST(ExampleFiles, the_format_8_example_loads_through_the_8_to_9_step) {
  // Written by format 8's writer and kept as it was (migration_8_to_9_test.cpp checks its content: no faces).
  std::string text = test::readTestFile("example-v8.inkbetween.json");
  ASSERT_NE(text.find(R"("version":8,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatEightDocument());
}

TEST(ExampleFiles, the_format_7_example_loads_through_the_7_to_8_step) {
  // Written by format 7's writer and kept as it was (migration_7_to_8_test.cpp checks its content: no trees).
  std::string text = test::readTestFile("example-v7.inkbetween.json");
  ASSERT_NE(text.find(R"("version":7,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::formatSevenDocument());
}

TEST(ExampleFiles, the_format_6_example_loads_through_the_6_to_7_step) {
  // Written by format 6's writer and kept as it was (migration_6_to_7_test.cpp checks its content: no paths, no group limits).
  std::string text = test::readTestFile("example-v6.inkbetween.json");
  ASSERT_NE(text.find(R"("version":6,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::tiltDocument());
}

TEST(ExampleFiles, the_format_5_example_loads_through_the_5_to_6_step) {
  // Written by format 5's writer and kept as it was (migration_5_to_6_test.cpp checks its content).
  std::string text = test::readTestFile("example-v5.inkbetween.json");
  ASSERT_NE(text.find(R"("version":5,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().scene.camera.output, test::outputDocument().scene.camera.output);
}

TEST(ExampleFiles, the_format_4_example_loads_as_before) {
  // Written by format 4's writer and kept as it was: it opens through the 4 -> 5 and 5 -> 6
  // migrations (the latter reads the air stroke's resting flow as ticks).
  std::string text = test::readTestFile("example-v4.inkbetween.json");
  ASSERT_NE(text.find(R"("version":4,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::withFlowAsTicks(test::riggedDocument()));
}

TEST(ExampleFiles, the_format_3_example_loads_as_before) {
  // Written by format 3's writer and kept as it was: it opens through the 3 -> 4 migration.
  std::string text = test::readTestFile("example-v3.inkbetween.json");
  ASSERT_NE(text.find(R"("version":3,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::withFlowAsTicks(test::levelThreeDocument()));
}

TEST(ExampleFiles, the_format_2_example_loads_as_before) {
  // Written by format 2's writer and kept as it was: it opens through the 2 -> 3 migration.
  std::string text = test::readTestFile("example-v2.inkbetween.json");
  ASSERT_NE(text.find(R"("version":2,)"), std::string::npos);
  LoadResult r = loadProject(text);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), test::modelDocument());
}

TEST(ExampleFiles, the_format_1_example_saves_as_the_current_format_with_the_same_drawing) {
  std::string v1 = test::readTestFile("example.inkbetween.json");
  LoadResult r = loadProject(v1);
  ASSERT_TRUE(r.ok()) << r.error();
  std::string v2 = saveProject(r.value());
  EXPECT_EQ(v2.rfind(R"({"format":"inkbetween","version":)" + std::to_string(kFormatVersion) + ",", 0), 0u) << v2.substr(0, 40);
  // The strokes are written exactly as format 1 wrote them.
  auto strokes = [](const std::string& t) { return t.substr(t.find("\"strokes\""), t.find("\n]") - t.find("\"strokes\"")); };
  EXPECT_EQ(strokes(v2), strokes(v1));
  LoadResult again = loadProject(v2);
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_EQ(again.value(), r.value());
}

TEST(ExampleFiles, a_file_from_a_later_version_with_unknown_fields_opens) {
  LoadResult r = loadProject(test::readTestFile("unknown-fields.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  ASSERT_EQ(r.value().strokes.size(), 1u);
  EXPECT_EQ(r.value().strokes[0].path.widths[1], 2.0f);
}

TEST(ExampleFiles, broken_files_are_refused_with_their_reason) {
  struct Case {
    const char* file;
    const char* error;
  };
  const Case cases[] = {
      {"newer-version.inkbetween.json", "version: file is from a newer Inkbetween (format 12); this version reads up to 11"},
      {"not-inkbetween.json", "format: missing, so this is not an Inkbetween project (expected \"inkbetween\")"},
      {"duplicate-ids.inkbetween.json", "strokes[1].id: duplicate id \"s1\" (also strokes[0].id) (a format-1 file)"},
      {"points-not-3n+1.inkbetween.json", "strokes[1].path.points: expected 3n+1 control points (x, y pairs), got 3 points (a format-1 file)"},
      {"infinite-fill.inkbetween.json", "strokes[1].style.fill[2]: 1e999 is not a finite number (a format-1 file)"},
      {"truncated.inkbetween.json", "strokes[1].style: malformed JSON at byte 700: unterminated string (a format-1 file)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    std::string text = test::readTestFile(c.file);
    ASSERT_FALSE(text.empty());
    LoadResult r = loadProject(text);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error(), c.error);
  }
}

TEST(HugeFiles, a_200_MB_text_is_refused_by_its_size_without_a_byte_being_read) {
  // 200 MB of address space that may not be read at all: touching it would crash the test.
  const std::size_t size = std::size_t(200) << 20;
  void* pages = mmap(nullptr, size, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(pages, MAP_FAILED);
  LoadResult r = loadProject(std::string_view(static_cast<const char*>(pages), size));
  munmap(pages, size);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "top level: the text is 209715200 bytes, more than the limit of 134217728");
}

}  // namespace ink
