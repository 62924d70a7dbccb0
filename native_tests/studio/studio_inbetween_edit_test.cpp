// Editing an in-between makes an extreme (dissertation 3.4: changing "the ordering and the shape
// of the underlying curves ... will implicitly generate a new extreme frame"): any edit with any
// tool on the in-between at the sliders first puts in an extreme there drawn as the in-between
// looks, then edits it, as one undo step.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

const Model& boxModel(const Studio& s) { return s.document().models.at(0); }

/// The box of makeTwoExtremes with the sliders at yaw 45: the in-between halfway between them.
struct AtInbetween {
  Studio s;
  test::TwoExtremes t;
  std::string before;              // the project as saved before any edit of the in-between
  std::vector<Stroke> inbetween;   // what the paper shows there
  explicit AtInbetween(double yaw = 45) {
    t = test::makeTwoExtremes(s);
    EXPECT_TRUE(s.setTool("pen").ok());
    EXPECT_TRUE(s.setChannel("yaw", yaw).ok());
    EXPECT_EQ(s.shown(), Shown::Inbetween);
    EXPECT_TRUE(s.canDraw());
    s.frame();
    for (std::size_t i = 0; i < s.shownStrokeCount(); ++i) inbetween.push_back(*s.shownStroke(i));
    before = s.saveProject();
  }
  /// The extreme the edit made, after checking there is exactly one more than before.
  const Extreme& made() const {
    const Model& m = boxModel(s);
    EXPECT_EQ(m.extremes.size(), 3u);
    return m.extremes.back();
  }
  /// One undo takes the edit and the extreme back: the very same file; redo brings both again.
  void undoIsOneStep() {
    const std::string after = s.saveProject();
    ASSERT_TRUE(s.undo().ok());
    EXPECT_EQ(s.saveProject(), before);
    EXPECT_EQ(boxModel(s).extremes.size(), 2u);
    EXPECT_EQ(s.shown(), Shown::Inbetween) << "the sliders still stand between the extremes";
    ASSERT_TRUE(s.redo().ok());
    EXPECT_EQ(s.saveProject(), after);
    EXPECT_EQ(s.shown(), Shown::Extreme);
  }
};

/// Whether `curve` is the in-between's curve of the same id, point for point.
void expectShapedAsInbetween(const Stroke& curve, const std::vector<Stroke>& inbetween) {
  for (const Stroke& b : inbetween) {
    if (b.id != curve.id) continue;
    ASSERT_EQ(curve.path.points.size(), b.path.points.size()) << curve.id;
    for (std::size_t i = 0; i < b.path.points.size(); ++i)
      EXPECT_NEAR(glm::distance(curve.path.points[i], b.path.points[i]), 0, 1e-9) << curve.id;
    EXPECT_EQ(curve.style.color, b.style.color);
    return;
  }
  ADD_FAILURE() << curve.id << " is not in the in-between";
}

}  // namespace

TEST(EditInbetween, a_pen_stroke_makes_the_extreme_there_from_the_inbetween_and_draws_on_it) {
  AtInbetween a;
  ASSERT_TRUE(test::drawLine(a.s, {100, 400}, {300, 420}).ok());
  const Extreme& e = a.made();
  EXPECT_EQ(e.coords, (std::vector<double>{45, 0}));
  ASSERT_EQ(e.curves.size(), 3u) << "the two curves of the model and the stroke";
  expectShapedAsInbetween(e.curves[0], a.inbetween);
  expectShapedAsInbetween(e.curves[1], a.inbetween);
  EXPECT_NEAR(e.curves[2].path.points.front().y, 400, 2);
  EXPECT_EQ(a.s.shown(), Shown::Extreme);
  EXPECT_EQ(a.s.sliders().editing, e.id);
  EXPECT_EQ(a.s.note(), "New extreme 3 at Y 45°, X 0°");
  EXPECT_EQ(a.s.noteCount(), 1);
  EXPECT_EQ(a.s.undoLabel(), "Draw");
  // The other extremes know the new curve (hidden there), so the model stays in-betweenable.
  for (const Extreme& other : boxModel(a.s).extremes) EXPECT_EQ(other.curves.size(), 3u);
  a.undoIsOneStep();
  EXPECT_EQ(a.s.note(), "") << "undo takes the note back with the extreme";
}

TEST(EditInbetween, in_betweening_goes_on_through_the_new_extreme) {
  AtInbetween a;
  ASSERT_TRUE(test::drawLine(a.s, {100, 400}, {300, 420}).ok());
  // Halfway between the new extreme (x 120 at yaw 45) and the side one (x 140 at 90).
  ASSERT_TRUE(a.s.setChannel("yaw", 67.5).ok());
  EXPECT_EQ(a.s.shown(), Shown::Inbetween);
  a.s.frame();
  ASSERT_GE(a.s.shownStrokeCount(), 2u);
  EXPECT_NEAR(a.s.shownStroke(0)->path.points.front().x, 130, 0.5);
}

TEST(EditInbetween, the_saved_file_keeps_the_extreme_and_opens_with_it) {
  AtInbetween a;
  ASSERT_TRUE(test::drawLine(a.s, {100, 400}, {300, 420}).ok());
  const std::string saved = a.s.saveProject();
  Studio b;
  ASSERT_TRUE(b.openProject(saved).ok());
  EXPECT_EQ(b.document().models.at(0).extremes.size(), 3u);
  const Extreme& opened = b.document().models.at(0).extremes.back();
  EXPECT_EQ(opened.coords, a.made().coords);
  ASSERT_EQ(opened.curves.size(), a.made().curves.size());
  for (std::size_t i = 0; i < opened.curves.size(); ++i) {
    EXPECT_EQ(opened.curves[i].id, a.made().curves[i].id);
    EXPECT_GE(opened.curves[i].samples.size(), 2u) << "samples to oversketch it by";
  }
  EXPECT_EQ(b.saveProject(), saved);
}

TEST(EditInbetween, a_gesture_that_changes_nothing_makes_no_extreme) {
  AtInbetween a;
  // A select tap on a curve selects it on the in-between (nothing is made).
  ASSERT_TRUE(a.s.setTool("select").ok());
  ASSERT_TRUE(test::tap(a.s, {200, 100}).ok());
  EXPECT_EQ(a.s.selectionCount(), 1u);
  EXPECT_EQ(a.s.shown(), Shown::Inbetween);
  EXPECT_EQ(a.s.saveProject(), a.before);
  // An eraser stroke over empty paper, and a pen stroke cancelled.
  ASSERT_TRUE(a.s.setTool("eraser").ok());
  ASSERT_TRUE(test::drawLine(a.s, {500, 500}, {600, 520}).ok());
  ASSERT_TRUE(a.s.setTool("pen").ok());
  using namespace pointer_record;
  std::vector<double> cancelled;
  for (int k = 0; k < 3; ++k)
    cancelled.insert(cancelled.end(), {double(k == 0 ? Down : Move), 0, 0, 400.0 + 10 * k, 500, 0.5, 0, 0, 10.0 * k});
  cancelled.insert(cancelled.end(), {double(Cancel), 0, 0, 430, 500, 0.5, 0, 0, 30});
  ASSERT_TRUE(a.s.pointer(cancelled.data(), 4).ok());
  EXPECT_EQ(a.s.saveProject(), a.before);
  EXPECT_EQ(a.s.shown(), Shown::Inbetween);
  EXPECT_EQ(a.s.noteCount(), 0);
  EXPECT_EQ(a.s.undoLabel(), "Transform") << "no step was added (makeTwoExtremes's last)";
}

TEST(EditInbetween, select_and_drag_moves_the_curve_of_the_new_extreme) {
  AtInbetween a;
  ASSERT_TRUE(a.s.setTool("select").ok());
  ASSERT_TRUE(test::drag(a.s, {200, 100}, {200, 150}).ok());
  const Extreme& e = a.made();
  EXPECT_NEAR(e.curves[0].path.points.front().y, 150, 1) << "the top line moved down 50 px";
  expectShapedAsInbetween(e.curves[1], a.inbetween);
  EXPECT_EQ(a.s.undoLabel(), "Move");
  a.undoIsOneStep();
}

TEST(EditInbetween, each_selection_command_on_the_inbetween_makes_one_extreme) {
  struct Case {
    const char* name;
    std::function<Result<>(Studio&)> edit;
  };
  const std::vector<Case> cases = {
      {"delete", [](Studio& s) { return s.deleteSelection(); }},
      {"duplicate", [](Studio& s) { return s.duplicateSelection(); }},
      {"colour", [](Studio& s) { return s.setSelectionColour(1, 0, 0, 1); }},
      {"fill", [](Studio& s) { return s.setSelectionFill(true, 0, 0, 1, 1); }},
      {"width", [](Studio& s) { return s.scaleSelectionWidth(2); }},
      {"close", [](Studio& s) { return s.toggleClosed(); }},
      {"transform", [](Studio& s) { return s.transformSelection(10, 5, 15, 1.2, 1.2); }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    AtInbetween a;
    ASSERT_TRUE(a.s.setTool("select").ok());
    ASSERT_TRUE(test::tap(a.s, {200, 100}).ok());
    ASSERT_EQ(a.s.selectionCount(), 1u);
    ASSERT_TRUE(c.edit(a.s).ok());
    const Extreme& e = a.made();
    EXPECT_NE(e.curves, boxModel(a.s).extremes[0].curves);
    EXPECT_EQ(a.s.shown(), Shown::Extreme);
    EXPECT_EQ(a.s.noteCount(), 1);
    a.undoIsOneStep();
  }
}

TEST(EditInbetween, a_sorting_order_or_visibility_change_makes_the_extreme_with_that_order) {
  {
    AtInbetween a;
    ASSERT_TRUE(a.s.sortingOrder().has_value()) << "the in-between's order is listed";
    const std::string top = a.s.sortingOrder()->curves.back().id;
    ASSERT_TRUE(a.s.moveCurve(top, 0).ok());
    EXPECT_EQ(a.made().curves.front().id, top);
    EXPECT_EQ(boxModel(a.s).extremes[0].curves.back().id, top) << "the other extremes keep theirs";
    a.undoIsOneStep();
  }
  {
    AtInbetween a;
    const std::string first = a.s.sortingOrder()->curves.front().id;
    ASSERT_TRUE(a.s.setCurveVisible(first, false).ok());
    EXPECT_FALSE(a.made().curves.front().visible);
    a.undoIsOneStep();
  }
}

TEST(EditInbetween, the_group_tool_moves_picked_points_of_the_new_extreme) {
  AtInbetween a;
  ASSERT_TRUE(a.s.setTool("group").ok());
  ASSERT_TRUE(a.s.setPickShape("box").ok());
  ASSERT_TRUE(test::drag(a.s, {50, 50}, {400, 150}).ok());  // picks the top line's points
  EXPECT_GT(a.s.pickedPointCount(), 0u);
  EXPECT_EQ(a.s.saveProject(), a.before) << "picking is no edit";
  ASSERT_TRUE(a.s.transformPoints(0, 30, 0, 1, 1).ok());
  const Extreme& e = a.made();
  EXPECT_NEAR(e.curves[0].path.points.front().y, 130, 1);
  a.undoIsOneStep();
}

TEST(EditInbetween, the_eraser_erases_in_the_new_extreme) {
  AtInbetween a;
  ASSERT_TRUE(a.s.setTool("eraser").ok());
  ASSERT_TRUE(test::drawLine(a.s, {200, 60}, {200, 140}).ok());
  const Extreme& e = a.made();
  int visible = 0;
  for (const Stroke& c : e.curves) visible += c.visible;
  EXPECT_LT(visible, 2) << "the top line is gone from the new extreme";
  EXPECT_EQ(a.s.undoLabel(), "Erase");
  a.undoIsOneStep();
}

TEST(EditInbetween, every_channel_of_the_model_gives_the_new_extreme_its_place) {
  Studio s;
  test::TwoExtremes t = test::makeTwoExtremes(s);
  const std::string smile = s.addChannel(t.model, "smile", 0, 1, 0).value();
  ASSERT_TRUE(s.setChannel(smile, 1).ok());
  ASSERT_TRUE(s.setChannel("yaw", 0).ok());
  ASSERT_TRUE(s.createExtreme().ok());  // yaw 0, smile 1
  ASSERT_TRUE(s.setChannel("yaw", 30).ok());
  ASSERT_TRUE(s.setChannel(smile, 0.25).ok());
  ASSERT_TRUE(s.setChannel("pitch", -10).ok());
  ASSERT_TRUE(s.setTool("pen").ok());
  EXPECT_EQ(s.shown(), Shown::Inbetween);
  ASSERT_TRUE(test::drawLine(s, {100, 400}, {300, 420}).ok());
  const Model& m = s.document().models.at(0);
  ASSERT_EQ(m.extremes.size(), 4u);
  EXPECT_EQ(m.extremes.back().coords, (std::vector<double>{30, -10, 0.25}));
  EXPECT_EQ(s.note(), "New extreme 4 at Y 30°, X -10°, smile 0.25");
}

TEST(EditInbetween, past_the_extremes_the_new_extreme_is_what_the_clamped_inbetween_shows) {
  AtInbetween a(200);  // yaw 0 and 90 leave 90..360 uncovered: 200 clamps to the side extreme
  ASSERT_TRUE(test::drawLine(a.s, {100, 400}, {300, 420}).ok());
  const Extreme& e = a.made();
  EXPECT_EQ(e.coords[0], 200);
  expectShapedAsInbetween(e.curves[0], a.inbetween);
  EXPECT_NEAR(e.curves[0].path.points.front().x, 140, 1e-6) << "as the side extreme";
}

TEST(EditInbetween, a_slider_on_an_extreme_edits_it_and_makes_none) {
  AtInbetween a;
  ASSERT_TRUE(a.s.setChannel("yaw", 90.00001).ok());  // the file cannot tell this from 90
  EXPECT_EQ(a.s.shown(), Shown::Extreme);
  EXPECT_EQ(a.s.sliders().editing, a.t.side);
  ASSERT_TRUE(test::drawLine(a.s, {100, 400}, {300, 420}).ok());
  EXPECT_EQ(boxModel(a.s).extremes.size(), 2u);
}

TEST(EditInbetween, the_camera_view_stays_view_only_and_says_so) {
  AtInbetween a;
  ASSERT_TRUE(a.s.addInstance("").ok());
  a.s.setCameraView(true);
  EXPECT_FALSE(a.s.canDraw());
  Result<> r = test::drawLine(a.s, {100, 400}, {300, 420});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("view only"), std::string::npos) << r.error();
  EXPECT_EQ(boxModel(a.s).extremes.size(), 2u);
}

TEST(EditInbetween, the_autosave_writes_the_model_with_its_new_extreme) {
  AtInbetween a;
  const std::uint64_t stamp = a.s.autosaveStamp();
  ASSERT_TRUE(test::drawLine(a.s, {100, 400}, {300, 420}).ok());
  AutosaveChanges c = a.s.autosaveChanges(stamp);
  bool model = false;
  for (const io::ProjectRecord& r : c.records) model = model || r.key == "model:" + a.t.model;
  EXPECT_TRUE(model);
}

TEST(EditInbetween, a_two_stroke_deformation_makes_the_extreme_on_its_second_stroke) {
  AtInbetween a;
  ASSERT_TRUE(a.s.setTool("deform").ok());
  ASSERT_TRUE(test::drawLine(a.s, {130, 100}, {310, 100}).ok());  // along the top line: the source
  EXPECT_TRUE(a.s.deformSourceReady());
  EXPECT_EQ(a.s.saveProject(), a.before) << "the source stroke is no edit";
  ASSERT_TRUE(test::drawThrough(a.s, {{130, 100}, {175, 115}, {220, 130}, {265, 115}, {310, 100}}).ok());
  EXPECT_EQ(a.s.toolMessage(), "");
  const Extreme& e = a.made();
  EXPECT_NE(e.curves[0].path, a.inbetween[0].path) << "bent";
  EXPECT_EQ(a.s.undoLabel(), "Deform");
  a.undoIsOneStep();
}

TEST(EditInbetween, on_a_rigged_example_the_inbetween_at_the_sliders_is_drawn_on_too) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(s.openProject(test::exampleText("hand")).ok());
  ASSERT_TRUE(s.selectModel(s.document().models.at(0).id).ok());
  ASSERT_TRUE(s.setChannel("yaw", 33).ok());
  ASSERT_EQ(s.shown(), Shown::Inbetween);
  ASSERT_TRUE(s.setTool("pen").ok());
  const std::size_t extremes = s.document().models.at(0).extremes.size();
  const std::string before = s.saveProject();
  ASSERT_TRUE(test::drawLine(s, {20, 20}, {120, 40}).ok());
  const Model& m = s.document().models.at(0);
  ASSERT_EQ(m.extremes.size(), extremes + 1);
  EXPECT_TRUE(m.extremes.back().partCoords.empty()) << "an extreme of the whole model";
  EXPECT_EQ(m.extremes.back().curves.size(), m.extremes.front().curves.size());
  Studio b;
  ASSERT_TRUE(b.openProject(s.saveProject()).ok()) << "the file with the new extreme is sound";
  ASSERT_TRUE(s.undo().ok());
  EXPECT_EQ(s.saveProject(), before);
}

}  // namespace ink
