// The step from format 4 (skeletons) to format 5 (the camera's output), alone (throughStep) and
// through loadProject with the checked-in format-4 example.
#include <gtest/gtest.h>

#include "core/io/migrations.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "migration_cases.hpp"
#include "skeleton_fixtures.hpp"

namespace ink {

namespace {
// In format 4 "output" was an unknown field of the camera: opened as format 4 it must not size
// the picture; the step gives every format-4 file the same 1280x720 picture on the paper.
const char* kFormat4WithLaterNames = R"({"format":"inkbetween","version":4,"strokes":[],
  "scene":{"instances":[],"camera":{"position":[0,0,-1000],"orientation":[0,0,0],"zoom":1,
    "output":{"width":333,"height":"tall","background":"mauve"}}}})";

void expectDefaultOutput(const Document& d) {
  const CameraOutput& o = d.scene.camera.output;
  EXPECT_EQ(o.width, 1280);
  EXPECT_EQ(o.height, 720);
  EXPECT_EQ(o.background, OutputBackground::Paper);
  EXPECT_TRUE(o.safeArea);
}

const bool registeredFormat4 = test::registerMigrationCase({4, kFormat4WithLaterNames, expectDefaultOutput});
}  // namespace

TEST(Migration4To5, is_the_fourth_step_of_the_real_table) {
  ASSERT_GE(io::projectMigrations().steps.size(), 4u);
  EXPECT_EQ(io::projectMigrations().steps[3].from, 4);
  EXPECT_GE(kFormatVersion, 5);
  EXPECT_TRUE(registeredFormat4);
}

TEST(Migration4To5, gives_any_output_the_1280x720_picture_on_the_paper) {
  Document d = test::outputDocument();
  ASSERT_TRUE(io::projectMigrations().steps[3].fill(d).ok());
  expectDefaultOutput(d);
  d.scene.camera.output = test::outputDocument().scene.camera.output;
  EXPECT_EQ(d, test::outputDocument());  // and nothing else
}

TEST(Migration4To5, an_output_a_format_4_reader_ignored_keeps_meaning_nothing) {
  LoadResult r = loadProject(kFormat4WithLaterNames);
  ASSERT_TRUE(r.ok()) << r.error();
  expectDefaultOutput(r.value());
  std::string v5 = kFormat4WithLaterNames;
  v5.replace(v5.find("\"version\":4"), 11, "\"version\":5");
  LoadResult refused = loadProject(v5);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "scene.camera.output.height: expected an integer, got a string (a format-5 file)");
}

TEST(Migration4To5, the_format_4_example_opens_with_the_default_output_and_saves_as_format_5) {
  LoadResult r = loadProject(test::readTestFile("example-v4.inkbetween.json"));
  ASSERT_TRUE(r.ok()) << r.error();
  expectDefaultOutput(r.value());
  const std::string saved = saveProject(r.value());
  EXPECT_EQ(saved.rfind(test::currentHeader(), 0), 0u) << saved.substr(0, 40);
  EXPECT_NE(saved.find(R"("output":{"width":1280,"height":720,"background":"paper","safeArea":true})"), std::string::npos);
}

TEST(Migration4To5, outputs_out_of_range_are_refused_with_their_path) {
  const std::string start = test::currentHeader() + R"("strokes":[],"scene":{"instances":[],"camera":{"output":)";
  struct Case {
    const char* output;
    const char* error;
  } cases[] = {
      {R"({"width":15,"height":720})", "scene.camera.output.width: expected an integer from 16 to 8192, got 15"},
      {R"({"width":1280,"height":8193})", "scene.camera.output.height: expected an integer from 16 to 8192, got 8193"},
      {R"({"width":1280.5,"height":720})", "scene.camera.output.width: expected an integer from 16 to 8192, got 1280.5"},
      {R"({"height":720})", "scene.camera.output.width: required field is missing"},
      {R"({"width":1280,"height":720,"background":"mauve"})",
       "scene.camera.output.background: expected \"paper\" or \"transparent\", got \"mauve\""},
      {R"({"width":1280,"height":720,"safeArea":1})", "scene.camera.output.safeArea: expected true or false, got a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.output);
    LoadResult r = loadProject(start + c.output + "}}}");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error(), c.error);
  }
}

}  // namespace ink
