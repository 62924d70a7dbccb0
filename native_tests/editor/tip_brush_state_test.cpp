// The pen's brush never keeps a tip the project does not have (after another project is opened,
// a tip removed, or its "Add brush tip" undone), so every stroke drawn saves and opens; the
// project's tips stay within the PNG budget and the name limit the file holds.
#include <gtest/gtest.h>

#include "core/doc/name_limit.hpp"
#include "core/editor/editor.hpp"
#include "core/io/project_json.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/editor/tip_png.hpp"

namespace ink {

using namespace ink::test;

namespace {

std::string addedTip(Editor& ed, std::uint8_t shade) {
  auto r = ed.addBrushTip("grain", tinyPng(shade));
  EXPECT_TRUE(r.ok()) << r.error();
  return r.value();
}

void paintWith(Editor& ed, const std::string& tipId, double y) {
  ed.brush().style.brush.kind = BrushKind::Paint;
  ed.brush().style.brush.tipId = tipId;
  draw(ed, line({100, y}, {400, y}));
}

void expectSavesAndOpens(const Editor& ed) {
  LoadResult back = loadProject(saveProject(ed.document()));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().strokes.size(), ed.document().strokes.size());
}

}  // namespace

TEST(TipBrushState, opening_another_project_puts_the_brush_on_the_round_tip) {
  Editor ed;
  std::string tip = addedTip(ed, 9);
  ed.brush().style.brush.tipId = tip;
  ed.replaceDocument(Document{});
  EXPECT_EQ(ed.brush().style.brush.tipId, "");
  paintWith(ed, ed.brush().style.brush.tipId, 100);
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  expectSavesAndOpens(ed);
}

TEST(TipBrushState, a_stroke_drawn_after_adding_its_tip_was_undone_gets_the_round_tip) {
  Editor ed;
  std::string tip = addedTip(ed, 9);
  ed.brush().style.brush.kind = BrushKind::Paint;
  ed.brush().style.brush.tipId = tip;
  ASSERT_TRUE(ed.undo());
  ASSERT_TRUE(ed.document().tips.empty());
  draw(ed, line({100, 100}, {400, 100}));
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.document().strokes[0].style.brush.tipId, "");
  EXPECT_EQ(ed.document().strokes[0].style.brush.kind, BrushKind::Paint);
  EXPECT_EQ(ed.brush().style.brush.tipId, "");
  expectSavesAndOpens(ed);
}

TEST(TipBrushState, a_stroke_with_a_tip_the_project_has_keeps_it) {
  Editor ed;
  std::string tip = addedTip(ed, 9);
  paintWith(ed, tip, 100);
  ASSERT_EQ(ed.document().strokes.size(), 1u);
  EXPECT_EQ(ed.document().strokes[0].style.brush.tipId, tip);
  EXPECT_EQ(ed.brush().style.brush.tipId, tip);
}

TEST(TipBrushState, removing_a_tip_clears_the_brush_only_when_it_is_the_brushs_and_removed) {
  Editor ed;
  std::string a = addedTip(ed, 1), b = addedTip(ed, 2);
  ed.brush().style.brush.tipId = a;
  EXPECT_FALSE(ed.removeBrushTip("t999").ok());
  EXPECT_EQ(ed.brush().style.brush.tipId, a);
  ASSERT_TRUE(ed.removeBrushTip(b).ok());
  EXPECT_EQ(ed.brush().style.brush.tipId, a);
  ASSERT_TRUE(ed.removeBrushTip(a).ok());
  EXPECT_EQ(ed.brush().style.brush.tipId, "");
}

TEST(TipBrushState, the_tips_pngs_together_stay_within_the_budget) {
  Editor ed;
  const std::string big = tinyPng(3, kMaxTipFileBytes - 200);  // just under a tip's own limit
  ASSERT_LE(big.size(), kMaxTipFileBytes);
  std::size_t added = 0;
  Result<std::string> r = std::string();
  while ((r = ed.addBrushTip("big", big)).ok()) ++added;
  EXPECT_EQ(added, kMaxTipBytesPerProject / big.size());
  EXPECT_LT(added, kMaxTipsPerProject);
  EXPECT_EQ(r.error(), "the project's brush tips can hold at most 32 MiB of PNG together (" +
                         std::to_string(added * big.size() >> 10) + " KiB are in use)");
  // A small tip still fits in what is left.
  EXPECT_TRUE(ed.addBrushTip("small", tinyPng(4)).ok());
  LoadResult back = loadProject(saveProject(ed.document()));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().tips.size(), added + 1);
}

TEST(TipBrushState, a_name_longer_than_the_file_holds_is_refused) {
  Editor ed;
  const std::string longest(kMaxNameBytes, 'a'), tooLong(kMaxNameBytes + 1, 'a');
  auto r = ed.addBrushTip(tooLong, tinyPng(1));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "a brush tip name is at most 4096 bytes");
  EXPECT_TRUE(ed.document().tips.empty());
  r = ed.addBrushTip(longest, tinyPng(1));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(ed.renameBrushTip(r.value(), tooLong).error(), "a brush tip name is at most 4096 bytes");
  EXPECT_EQ(ed.document().tips[0].name, longest);
  LoadResult back = loadProject(saveProject(ed.document()));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().tips[0].name, longest);
}

}  // namespace ink
