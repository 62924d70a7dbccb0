// The camera's output in the studio: setting it (one undo step, refusals that change nothing),
// camera view framed on its field at any canvas size, and output frames drawn at its size as a
// function of the project and the frame number alone.
#include <gtest/gtest.h>

#include "core/render/view_transform.hpp"
#include "core/studio/output_framing.hpp"
#include "core/studio/studio.hpp"
#include "native_tests/render/render_fixtures.hpp"
#include "studio_script.hpp"

namespace ink {
namespace {

// The field's centre on the canvas, CSS px.
Vec2 fieldCentreOnCanvas(const View& v) { return kFieldCentre * v.zoom + Vec2{v.panX, v.panY}; }

std::vector<unsigned char> bytesOf(const std::vector<InkVertex>& v) {
  return std::vector<unsigned char>(reinterpret_cast<const unsigned char*>(v.data()),
                                    reinterpret_cast<const unsigned char*>(v.data() + v.size()));
}

struct House : ::testing::Test {
  Studio s;
  void SetUp() override {
    ASSERT_TRUE(s.resize(800, 600, 1).ok());
    ASSERT_TRUE(s.openProject(test::exampleText("house")).ok());
    ASSERT_TRUE(s.cameraView());  // an animation without a sketch opens on the camera's picture
  }
};

TEST_F(House, camera_view_frames_the_field_whole_and_centred_at_any_canvas_size) {
  for (Vec2 size : {Vec2{800, 600}, Vec2{400, 900}, Vec2{1900, 500}}) {
    ASSERT_TRUE(s.resize(size.x, size.y, 2).ok());
    const View& v = s.view();
    const Vec2 c = fieldCentreOnCanvas(v);
    EXPECT_NEAR(c.x, size.x / 2, 1e-9);
    EXPECT_NEAR(c.y, size.y / 2, 1e-9);
    const double wide = 1280 * v.zoom, tall = 720 * v.zoom;
    EXPECT_LE(wide, size.x + 1e-9);
    EXPECT_LE(tall, size.y + 1e-9);
    // Fitted along its tighter side, with room for the guides.
    EXPECT_NEAR(std::max(wide / size.x, tall / size.y), kFieldFitFill, 1e-9);
  }
}

TEST_F(House, a_hand_pan_keeps_its_view_through_resizes_until_F_fits_the_field_again) {
  ASSERT_TRUE(s.setView(10, 20, 2, 0).ok());
  ASSERT_TRUE(s.resize(500, 500, 1).ok());
  EXPECT_EQ(s.view().zoom, 2);
  EXPECT_EQ(s.view().panX, 10);
  s.fitToDrawing();  // F in camera view
  EXPECT_NEAR(fieldCentreOnCanvas(s.view()).x, 250, 1e-9);
  ASSERT_TRUE(s.resize(700, 300, 1).ok());
  EXPECT_NEAR(fieldCentreOnCanvas(s.view()).y, 150, 1e-9);
}

TEST_F(House, leaving_camera_view_puts_the_papers_view_back) {
  s.setCameraView(false);
  ASSERT_TRUE(s.setView(-30, 45, 1.5, 0).ok());
  s.setCameraView(true);
  EXPECT_NE(s.view().zoom, 1.5);
  s.setCameraView(false);
  EXPECT_EQ(s.view().panX, -30);
  EXPECT_EQ(s.view().panY, 45);
  EXPECT_EQ(s.view().zoom, 1.5);
}

TEST_F(House, a_turned_view_stays_turned_in_camera_view_and_frames_the_turned_field_but_the_output_never_turns) {
  s.setCameraView(false);
  ASSERT_TRUE(s.setView(-30, 45, 1.5, 90).ok());
  s.setCameraView(true);
  // The rotated view is just a view: camera view keeps it, and fits the field as turned (on its
  // side, 720 px wide and 1280 tall on screen).
  const View& v = s.view();
  EXPECT_EQ(v.rotation, 90);
  EXPECT_NEAR(std::max(720 * v.zoom / 800, 1280 * v.zoom / 600), kFieldFitFill, 1e-9);
  const Vec2 c = sceneToScreen(kFieldCentre, v);
  EXPECT_NEAR(c.x, 400, 1e-9);
  EXPECT_NEAR(c.y, 300, 1e-9);
  // The output's frames are upright whatever the animator's view.
  Result<const RenderFrame*> turned = s.outputFrame(10);
  ASSERT_TRUE(turned.ok());
  EXPECT_EQ(turned.value()->view.rotation, 0);
  s.setCameraView(false);
  EXPECT_EQ(s.view().rotation, 90);  // the paper's own view back, turned as it was
  EXPECT_EQ(s.view().zoom, 1.5);
}

TEST_F(House, camera_view_dims_the_paper_outside_the_field_and_shows_the_safe_areas_it_is_asked_for) {
  const RenderFrame& withGuides = s.frame();
  const std::size_t guided = withGuides.overlay.indices.size();
  EXPECT_GT(guided, 0u);
  ASSERT_TRUE(s.setOutput(1280, 720, "paper", false).ok());
  EXPECT_LT(s.frame().overlay.indices.size(), guided);  // no dashed safe areas
  EXPECT_GT(s.frame().overlay.indices.size(), 0u);      // the frame and the dimming stay
}

TEST_F(House, the_output_is_one_undo_step_and_refusals_change_nothing) {
  const std::string before = s.saveProject();
  EXPECT_FALSE(s.setOutput(15, 720, "paper", true).ok());
  EXPECT_FALSE(s.setOutput(1280, 8193, "paper", true).ok());
  EXPECT_FALSE(s.setOutput(1280.5, 720, "paper", true).ok());
  EXPECT_FALSE(s.setOutput(std::nan(""), 720, "paper", true).ok());
  EXPECT_FALSE(s.setOutput(1280, 720, "mauve", true).ok());
  EXPECT_EQ(s.saveProject(), before);
  ASSERT_TRUE(s.setOutput(1080, 1080, "transparent", false).ok());
  EXPECT_EQ(s.output(), (CameraOutput{1080, 1080, OutputBackground::Transparent, false}));
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(s.saveProject(), before);
}

TEST_F(House, an_output_frame_is_the_output_size_with_the_field_filling_it) {
  ASSERT_TRUE(s.setOutput(1920, 1080, "paper", true).ok());
  Result<const RenderFrame*> f = s.outputFrame(20);
  ASSERT_TRUE(f.ok()) << f.error();
  const View& v = f.value()->view;
  EXPECT_EQ(v.widthCss, 1920);
  EXPECT_EQ(v.heightCss, 1080);
  EXPECT_EQ(v.devicePixelRatio, 1);
  EXPECT_NEAR(v.zoom, 1.5, 1e-12);                      // 1080 / 720
  EXPECT_NEAR(fieldCentreOnCanvas(v).x, 960, 1e-9);
  EXPECT_TRUE(f.value()->overlay.indices.empty());      // no guides in what is handed in
  EXPECT_FALSE(f.value()->document.indices.empty());    // the house is in it
  EXPECT_EQ(f.value()->paper[3], 1.0f);
  ASSERT_TRUE(s.setOutput(1920, 1080, "transparent", true).ok());
  EXPECT_EQ(s.outputFrame(20).value()->paper[3], 0.0f);
}

TEST_F(House, output_frames_depend_on_the_frame_number_alone_and_leave_the_paper_as_it_was) {
  s.goToFrame(7);
  const std::uint64_t revision = s.documentRevision();
  auto drawnAt = [&](double frame) {
    Result<const RenderFrame*> f = s.outputFrame(frame);
    EXPECT_TRUE(f.ok());
    return bytesOf(test::drawnTriangles(*f.value(), MeshId::Document));
  };
  const std::vector<unsigned char> at30 = drawnAt(30);
  for (double frame : {0.0, 29.0, 31.0, 71.0}) drawnAt(frame);
  EXPECT_EQ(drawnAt(30), at30);
  EXPECT_EQ(s.currentFrame(), 7);
  EXPECT_EQ(s.documentRevision(), revision);
}

// A rigged model keeps its parts' drawing order from frame to frame while playing; an output
// frame is drawn as when the project is opened at it, whatever was rendered before.
TEST(RiggedOutput, a_frame_rendered_after_its_predecessors_is_the_frame_rendered_alone) {
  // What the frame draws (wherever its render data lies in the arrays).
  auto vertices = [](Studio& s, double frame) {
    Result<const RenderFrame*> f = s.outputFrame(frame);
    EXPECT_TRUE(f.ok()) << f.error();
    return bytesOf(test::drawnTriangles(*f.value(), MeshId::Document));
  };
  Studio walked, alone;
  ASSERT_TRUE(walked.openProject(test::exampleText("hand")).ok());
  ASSERT_TRUE(alone.openProject(test::exampleText("hand")).ok());
  for (int f = 0; f < 30; ++f) vertices(walked, f);
  EXPECT_EQ(vertices(walked, 30), vertices(alone, 30));
  EXPECT_NE(vertices(alone, 30), vertices(alone, 0));  // the hand moves: the comparison can fail
}

TEST_F(House, an_output_frame_off_the_timeline_or_of_an_empty_scene_is_refused_with_why) {
  EXPECT_EQ(s.outputFrame(72).error(), "frame 72 is not on the timeline (0 to 71)");
  EXPECT_EQ(s.outputFrame(-1).error(), "frame -1 is not on the timeline (0 to 71)");
  EXPECT_FALSE(s.outputFrame(std::nan("")).ok());
  s.newProject();
  EXPECT_EQ(s.outputFrame(0).error(), "there is nothing to export: draw something, or place a model in the scene (+ Instance)");
}

// A sheet of key poses drawn on the sketch layer, no scene: every frame hands in the sketch.
TEST(SketchOutput, a_project_without_a_scene_hands_in_its_sketch_as_a_still) {
  Studio s;
  ASSERT_TRUE(s.resize(800, 600, 1).ok());
  ASSERT_TRUE(s.openProject(test::sketchOnlyText()).ok());
  ASSERT_TRUE(s.document().scene.instances.empty());
  ASSERT_FALSE(s.document().strokes.empty());
  Result<const RenderFrame*> f = s.outputFrame(0);
  ASSERT_TRUE(f.ok()) << f.error();
  const std::size_t inked = f.value()->document.indices.size();
  EXPECT_GT(inked, 0u);
  EXPECT_EQ(s.outputFrame(s.document().timeline.frameCount - 1).value()->document.indices.size(), inked);
  Result<std::string> svg = s.svgOfFrame(3);
  ASSERT_TRUE(svg.ok()) << svg.error();
  EXPECT_NE(svg.value().find("<path"), std::string::npos);
}

}  // namespace
}  // namespace ink
