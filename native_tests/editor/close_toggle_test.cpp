// Closing and opening the selected strokes (the L key): one undoable edit each way.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/oversketch_script.hpp"

namespace ink {

using namespace ink::test;

TEST(CloseToggle, closes_a_c_left_open_fills_it_and_opens_it_again) {
  Editor ed;
  ed.brush().fillClosed = true;
  ed.brush().style.fill = Rgba{0.9f, 0.8f, 0.2f, 1};
  drawScene(ed, arcSamples({200, 200}, 40, 20, 340));  // a C with a wide gap
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  Stroke c = ed.document().strokes[0];
  ASSERT_FALSE(c.closed);
  EXPECT_FALSE(ed.toggleSelectionClosed());  // nothing selected
  ed.selectAll();
  ASSERT_TRUE(ed.toggleSelectionClosed());
  EXPECT_EQ(ed.undoLabel(), "Close");
  const Stroke& closed = ed.document().strokes[0];
  EXPECT_TRUE(closed.closed);
  EXPECT_EQ(closed.path.points.front(), closed.path.points.back());
  EXPECT_EQ(closed.path.segmentCount(), c.path.segmentCount() + 1);  // the gap bridged
  ASSERT_TRUE(closed.style.fill);
  EXPECT_EQ(*closed.style.fill, (Rgba{0.9f, 0.8f, 0.2f, 1}));
  ASSERT_TRUE(ed.toggleSelectionClosed());
  EXPECT_EQ(ed.undoLabel(), "Open");
  EXPECT_FALSE(ed.document().strokes[0].closed);
  EXPECT_FALSE(ed.document().strokes[0].style.fill);
  ASSERT_TRUE(ed.undo());
  EXPECT_TRUE(ed.document().strokes[0].closed);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document().strokes[0], c);
}

TEST(CloseToggle, a_mixed_selection_closes_the_open_ones_and_dots_never_change) {
  Editor ed;
  drawScene(ed, arcSamples({200, 200}, 30, 0, 362));  // closes by itself
  drawScene(ed, arcSamples({400, 200}, 30, 0, 300));
  drawScene(ed, {Sample{600, 200}});                  // a dot
  ASSERT_EQ(ed.document().strokes.size(), 3u);
  ASSERT_TRUE(ed.document().strokes[0].closed);
  ed.selectAll();
  ASSERT_TRUE(ed.toggleSelectionClosed());
  EXPECT_TRUE(ed.document().strokes[1].closed);
  EXPECT_FALSE(ed.document().strokes[1].style.fill);  // the brush does not fill
  EXPECT_FALSE(ed.document().strokes[2].closed);
  ASSERT_TRUE(ed.toggleSelectionClosed());
  for (const Stroke& s : ed.document().strokes) EXPECT_FALSE(s.closed);
  ed.select({ed.document().strokes[2].id});
  EXPECT_FALSE(ed.toggleSelectionClosed());
}

TEST(CloseToggle, a_closed_c_stays_closed_when_corrected) {
  Editor ed;
  drawScene(ed, arcSamples({200, 200}, 40, 20, 340));
  ed.selectAll();
  ASSERT_TRUE(ed.toggleSelectionClosed());
  drawScene(ed, arcSamples({200, 201}, 40, 90, 200, 0.8));
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.undoLabel(), "Oversketch");
  EXPECT_TRUE(ed.document().strokes[0].closed);
}

}  // namespace ink
