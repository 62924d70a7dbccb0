// Colour across extremes: recolouring or filling a curve in one extreme reaches the same curve
// in every extreme when asked (the default where it had one colour everywhere), in one step.
#include <gtest/gtest.h>

#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

const Stroke& curveIn(const Studio& s, const std::string& model, const std::string& extreme, const std::string& id) {
  for (const DocumentModel& m : s.document().models)
    if (m.id == model)
      for (const Extreme& e : m.extremes)
        if (e.id == extreme)
          for (const Stroke& c : e.curves)
            if (c.id == id) return c;
  ADD_FAILURE() << "no curve " << id << " in " << extreme;
  static Stroke none;
  return none;
}

struct Scene {
  Studio s;
  test::TwoExtremes m;
  std::string curve;
  Scene() {
    m = test::makeTwoExtremes(s);
    EXPECT_TRUE(test::tap(s, {240, 230}));  // the second line, in the side extreme
    EXPECT_EQ(s.selectionCount(), 1u);
    curve = s.selectedIds().front();
  }
};

TEST(ColourAcross, a_curve_of_one_colour_everywhere_is_recoloured_in_every_extreme_in_one_undo_step) {
  Scene t;
  Studio& s = t.s;
  EXPECT_TRUE(s.selectionOneColourEverywhere());
  const Rgba before = curveIn(s, t.m.model, t.m.front, t.curve).style.color;
  ASSERT_TRUE(s.setSelectionColour(0.9, 0.1, 0.1, 1, true));
  EXPECT_EQ(s.undoLabel(), "Colour");
  const Rgba red{0.9f, 0.1f, 0.1f, 1};
  EXPECT_EQ(curveIn(s, t.m.model, t.m.side, t.curve).style.color, red);
  EXPECT_EQ(curveIn(s, t.m.model, t.m.front, t.curve).style.color, red);
  EXPECT_TRUE(s.selectionOneColourEverywhere());
  ASSERT_TRUE(s.undo());  // one undo takes back both extremes
  EXPECT_EQ(curveIn(s, t.m.model, t.m.front, t.curve).style.color, before);
  EXPECT_EQ(curveIn(s, t.m.model, t.m.side, t.curve).style.color, before);
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(curveIn(s, t.m.model, t.m.front, t.curve).style.color, red);
}

TEST(ColourAcross, recoloured_in_this_extreme_only_the_curve_then_differs_and_the_default_is_off) {
  Scene t;
  Studio& s = t.s;
  const Rgba before = curveIn(s, t.m.model, t.m.front, t.curve).style.color;
  ASSERT_TRUE(s.setSelectionColour(0.1, 0.2, 0.9, 1, false));
  EXPECT_EQ(curveIn(s, t.m.model, t.m.front, t.curve).style.color, before);
  EXPECT_EQ(curveIn(s, t.m.model, t.m.side, t.curve).style.color, (Rgba{0.1f, 0.2f, 0.9f, 1}));
  EXPECT_FALSE(s.selectionOneColourEverywhere());
}

TEST(ColourAcross, a_fill_goes_to_every_extreme_and_comes_off_again) {
  Scene t;
  Studio& s = t.s;
  ASSERT_TRUE(s.setSelectionFill(true, 0.95, 0.8, 0.6, 1, true));
  const Rgba skin{0.95f, 0.8f, 0.6f, 1};
  EXPECT_EQ(curveIn(s, t.m.model, t.m.front, t.curve).style.fill, std::optional<Rgba>(skin));
  EXPECT_EQ(curveIn(s, t.m.model, t.m.side, t.curve).style.fill, std::optional<Rgba>(skin));
  ASSERT_TRUE(s.setSelectionFill(false, 0, 0, 0, 1, true));
  EXPECT_FALSE(curveIn(s, t.m.model, t.m.front, t.curve).style.fill);
  EXPECT_FALSE(curveIn(s, t.m.model, t.m.side, t.curve).style.fill);
  EXPECT_FALSE(s.setSelectionFill(true, NAN, 0, 0, 1, true)) << "a colour that is not one is refused";
}

TEST(ColourAcross, the_sketch_layer_has_no_other_extremes) {
  Studio s;
  (void)s.resize(800, 600, 1);
  ASSERT_TRUE(test::drawLine(s, {100, 100}, {300, 100}));
  ASSERT_TRUE(s.selectAll());
  EXPECT_FALSE(s.selectionOneColourEverywhere());
  ASSERT_TRUE(s.setSelectionColour(0.9, 0.1, 0.1, 1, true));
  EXPECT_EQ(s.document().strokes.front().style.color, (Rgba{0.9f, 0.1f, 0.1f, 1}));
}

}  // namespace
}  // namespace ink
