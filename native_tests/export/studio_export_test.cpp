// The studio's vector export: the camera's frames from its own evaluators, and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/export/svg_writer.hpp"
#include "core/frame/frame_evaluator.hpp"
#include "core/studio/studio.hpp"
#include "native_tests/export/export_fixtures.hpp"

namespace ink {
namespace {

// A pen line from a to b (canvas CSS px), a sample every few px, a frame after each batch.
void drawLine(Studio& s, Vec2 a, Vec2 b) {
  std::vector<double> r;
  const int n = 40;
  for (int i = 0; i <= n; ++i) {
    const int phase = i == 0 ? pointer_record::Down : i == n ? pointer_record::Up : pointer_record::Move;
    const Vec2 p = glm::mix(a, b, double(i) / n);
    r.insert(r.end(), {double(phase), double(int(Device::Pen)), 0.0, p.x, p.y, 0.5, 0.0, 0.0, 4.0 * i});
  }
  for (std::size_t i = 0; i <= n; i += 3) {
    (void)s.pointer(r.data() + i * pointer_record::kSize, std::min<std::size_t>(3, n + 1 - i));
    s.frame();
  }
}

// Two lines made a model with one instance at the origin, where the camera at rest shows the
// scene as drawn (picture px = scene px).
void twoLineScene(Studio& s) {
  ASSERT_TRUE(s.resize(1280, 720, 1).ok());
  drawLine(s, {100, 100}, {300, 100});
  drawLine(s, {100, 200}, {300, 260});
  ASSERT_TRUE(s.selectAll().ok());
  ASSERT_TRUE(s.createModel("lines", true).ok());
  ASSERT_TRUE(s.addInstance("").ok());
}

std::string example(const std::string& name) {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/public/examples/" + name + ".inkbetween.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t visibleStrokes(const EvaluatedFrame& f) {
  std::size_t n = 0;
  for (const Stroke& s : f.drawing) n += s.visible ? 1 : 0;
  return n;
}

}  // namespace

TEST(StudioExport, refuses_without_instances_and_outside_the_timeline) {
  Studio s;
  EXPECT_EQ(s.svgOfFrame(0).error(), "there is nothing to export: draw something, or place a model in the scene (+ Instance)");
  EXPECT_EQ(s.beginLottie().error(), s.svgOfFrame(0).error());
  EXPECT_EQ(s.addLottieFrames(1).error(), "no Lottie export under way (begin one first)");
  EXPECT_FALSE(s.finishLottie().ok());
  twoLineScene(s);
  ASSERT_TRUE(s.setFrameCount(10).ok());
  EXPECT_EQ(s.svgOfFrame(10).error(), "frame 10 is outside the timeline (0 to 9)");
  EXPECT_EQ(s.svgOfFrame(-0.5).error(), "frame -0.5 is outside the timeline (0 to 9)");
  EXPECT_EQ(s.svgOfFrame(NAN).error(), "frame (not a number) is outside the timeline (0 to 9)");
  EXPECT_TRUE(s.svgOfFrame(9).ok());
  EXPECT_TRUE(s.svgOfFrame(4.5).ok()) << "an in-between frame";
}

TEST(StudioExport, svg_of_a_frame_is_the_cameras_picture_and_leaves_the_paper_alone) {
  Studio s;
  twoLineScene(s);
  s.goToFrame(3);
  const Shown shownBefore = s.shown();
  const std::size_t strokesShown = s.shownStrokeCount();
  const Result<std::string> svg = s.svgOfFrame(0);
  ASSERT_TRUE(svg.ok()) << svg.error();
  const std::vector<std::string> paths = test::elements(svg.value(), "path");
  ASSERT_EQ(paths.size(), 2u);
  const Box first = test::boundsOf(test::pathPoints(test::attribute(paths[0], "d")));
  EXPECT_NEAR(first.min.x, 100, 6);
  EXPECT_NEAR(first.max.x, 300, 6);
  EXPECT_NEAR(0.5 * (first.min.y + first.max.y), 100, 1);
  EXPECT_EQ(test::elements(svg.value(), "rect").size(), 1u) << "on the paper";
  EXPECT_EQ(s.currentFrame(), 3) << "the playhead stays";
  EXPECT_EQ(s.shown(), shownBefore);
  EXPECT_EQ(s.shownStrokeCount(), strokesShown);
}

TEST(StudioExport, svg_of_an_example_frame_is_that_frame_evaluated_on_its_own) {
  Studio s;
  ASSERT_TRUE(s.openProject(example("house")).ok());
  const Document& doc = s.document();
  const EvaluatedFrame f = evaluateFrame(doc.models, doc.scene, doc.timeline, 30);
  DrawingView v;
  v.strokes = StrokeRuns(f.drawing);
  v.paper = doc.paper;
  v.tips = doc.tips;
  EXPECT_EQ(s.svgOfFrame(30).value(), frameSvg(v, doc.scene.camera.output));
  EXPECT_EQ(s.svgOfFrame(30).value(), s.svgOfFrame(30).value()) << "deterministic";
}

TEST(StudioExport, lottie_in_slices_holds_every_frame_of_the_timeline) {
  Studio s;
  ASSERT_TRUE(s.openProject(example("house")).ok());
  const Document& doc = s.document();
  const int frames = doc.timeline.frameCount;
  ASSERT_TRUE(s.beginLottie().ok());
  int done = 0;
  while (done < frames) {
    const Result<int> r = s.addLottieFrames(10);
    ASSERT_TRUE(r.ok()) << r.error();
    EXPECT_EQ(r.value(), std::min(frames, done + 10)) << "progress: frames in so far";
    done = r.value();
  }
  const Result<std::string> text = s.finishLottie();
  ASSERT_TRUE(text.ok()) << text.error();
  const nlohmann::json j = nlohmann::json::parse(text.value());
  EXPECT_EQ(j["fr"], doc.timeline.fps);
  EXPECT_EQ(j["op"], frames);
  EXPECT_EQ(j["w"], doc.scene.camera.output.width);
  ASSERT_EQ(j["layers"].size(), std::size_t(frames) + 1) << "a layer a frame and the paper";
  FrameEvaluator frameByFrame;
  frameByFrame.setModels(doc.models);
  for (int k = 0; k < frames; k += 7)
    EXPECT_EQ(j["layers"][k]["shapes"].size(), visibleStrokes(frameByFrame.evaluate(doc.scene, doc.timeline, k)))
        << "frame " << k;
  EXPECT_FALSE(s.finishLottie().ok()) << "finished: nothing under way";
}

TEST(StudioExport, a_lottie_export_stops_when_the_project_changes_under_it) {
  Studio s;
  twoLineScene(s);
  ASSERT_TRUE(s.beginLottie().ok());
  ASSERT_TRUE(s.addLottieFrames(5).ok());
  ASSERT_TRUE(s.setFrameCount(20).ok());
  EXPECT_EQ(s.addLottieFrames(5).error(), "the project changed during the Lottie export: it was stopped, begin again");
  EXPECT_FALSE(s.finishLottie().ok());
  ASSERT_TRUE(s.beginLottie().ok());
  ASSERT_TRUE(s.addLottieFrames(100).ok());
  EXPECT_EQ(s.addLottieFrames(1).value(), 20) << "all in: nothing more added";
  EXPECT_TRUE(s.finishLottie().ok());
  EXPECT_EQ(s.addLottieFrames(0).error(), "no Lottie export under way (begin one first)");
}

}  // namespace ink
