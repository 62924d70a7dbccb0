// Brush tips through the editor: adding (checked by makeTip), renaming and removing are each one
// undoable edit, undone and redone exactly; refusals are values and change nothing; removing a
// tip takes it off the strokes painted with it, in the sketch layer and in every extreme.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "native_tests/editor/pointer_script.hpp"
#include "native_tests/editor/tip_png.hpp"

namespace ink {

using namespace ink::test;

namespace {

/// The document's tips with their decoded pixels (Document equality compares only id, name, png).
std::vector<std::vector<std::uint8_t>> pixelsOf(const Editor& ed) {
  std::vector<std::vector<std::uint8_t>> out;
  for (const BrushTip& t : ed.document().tips) out.push_back(t.rgba);
  return out;
}

void paintWithTip(Editor& ed, const std::string& tipId, double y) {
  ed.brush().style.brush.kind = BrushKind::Paint;
  ed.brush().style.brush.tipId = tipId;
  draw(ed, line({100, y}, {400, y}));
}

}  // namespace

TEST(TipEditor, an_added_tip_is_decoded_named_and_undone_exactly) {
  Editor ed;
  const Document before = ed.document();
  const std::string png = tinyPng(200);
  auto r = ed.addBrushTip("grain.png", png);
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value(), "t" + std::to_string(before.nextId));
  ASSERT_EQ(ed.document().tips.size(), 1u);
  const BrushTip& tip = ed.document().tips[0];
  EXPECT_EQ(tip.id, r.value());
  EXPECT_EQ(tip.name, "grain.png");
  EXPECT_EQ(tip.png, png);
  EXPECT_EQ(tip.width, 2);
  EXPECT_EQ(tip.height, 1);
  EXPECT_EQ(tip.rgba, (std::vector<std::uint8_t>{200, 0, 0, 255, 0, 200, 0, 128}));
  EXPECT_EQ(ed.undoLabel(), "Add brush tip");
  const Document added = ed.document();
  const auto addedPixels = pixelsOf(ed);

  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  EXPECT_TRUE(ed.document().tips.empty());
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(ed.document(), added);
  EXPECT_EQ(pixelsOf(ed), addedPixels);
}

TEST(TipEditor, each_tip_gets_its_own_id) {
  Editor ed;
  auto a = ed.addBrushTip("a", tinyPng(1)), b = ed.addBrushTip("b", tinyPng(2));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a.value(), b.value());
  EXPECT_EQ(b.value()[0], 't');
  EXPECT_EQ(ed.document().tips.back().id, b.value());
}

TEST(TipEditor, a_refused_tip_changes_nothing_and_says_why) {
  Editor ed;
  ASSERT_TRUE(ed.addBrushTip("kept", tinyPng(9)).ok());
  const Document before = ed.document();
  std::string corrupt = tinyPng(9);
  corrupt[45] ^= 0x55;  // inside IDAT's data: its CRC no longer matches
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"not a PNG file", "GIF89a"},
      {"corrupt PNG: bad CRC in chunk IDAT", corrupt},
      {"truncated PNG: it ends before IEND", tinyPng(9).substr(0, 65)},  // cut after IDAT
      {"a brush tip needs a name", ""},
  };
  for (const auto& [message, png] : cases) {
    auto r = ed.addBrushTip(png.empty() ? "" : "bad.png", png.empty() ? tinyPng(1) : png);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error(), message);
    EXPECT_EQ(ed.document(), before);
    EXPECT_EQ(ed.undoLabel(), "Add brush tip");  // no step of its own
  }
}

TEST(TipEditor, a_project_holds_at_most_64_tips) {
  Editor ed;
  for (std::size_t i = 0; i < kMaxTipsPerProject; ++i) ASSERT_TRUE(ed.addBrushTip("tip", tinyPng(std::uint8_t(i))).ok());
  const Document full = ed.document();
  auto r = ed.addBrushTip("one more", tinyPng(7));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "a project can hold at most 64 brush tips");
  EXPECT_EQ(ed.document(), full);
  EXPECT_EQ(ed.document().nextId, full.nextId);
}

TEST(TipEditor, renaming_changes_only_the_name_and_undoes) {
  Editor ed;
  std::string id = ed.addBrushTip("grain.png", tinyPng(5)).value();
  const Document before = ed.document();
  auto r = ed.renameBrushTip(id, "chalk");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(ed.document().tips[0].name, "chalk");
  EXPECT_EQ(ed.document().tips[0].png, before.tips[0].png);
  EXPECT_EQ(ed.document().tips[0].rgba, before.tips[0].rgba);
  EXPECT_EQ(ed.undoLabel(), "Rename brush tip");
  const Document renamed = ed.document();
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(ed.document(), renamed);

  EXPECT_EQ(ed.renameBrushTip("t999", "x").error(), "no brush tip t999");
  EXPECT_EQ(ed.renameBrushTip(id, "").error(), "a brush tip needs a name");
  EXPECT_EQ(ed.document(), renamed);
}

TEST(TipEditor, removing_a_tip_puts_its_strokes_on_the_round_tip_everywhere_and_undo_restores_them) {
  Editor ed;
  std::string grain = ed.addBrushTip("grain", tinyPng(5)).value(), chalk = ed.addBrushTip("chalk", tinyPng(6)).value();
  paintWithTip(ed, grain, 100);
  paintWithTip(ed, chalk, 200);
  paintWithTip(ed, grain, 300);
  // One grain stroke goes into a model; another is drawn in its extreme.
  ed.select({ed.document().strokes[2].id});
  ASSERT_TRUE(ed.createModel("leaf", true).ok());
  paintWithTip(ed, grain, 400);
  ASSERT_TRUE(ed.setTarget({}));
  const Document before = ed.document();
  const auto beforePixels = pixelsOf(ed);
  ASSERT_EQ(before.models.at(0).extremes.at(0).curves.size(), 2u);

  auto r = ed.removeBrushTip(grain);
  ASSERT_TRUE(r.ok()) << r.error();
  const Document& doc = ed.document();
  ASSERT_EQ(doc.tips.size(), 1u);
  EXPECT_EQ(doc.tips[0].id, chalk);
  ASSERT_EQ(doc.strokes.size(), 2u);
  EXPECT_EQ(doc.strokes[0].style.brush.tipId, "");
  EXPECT_EQ(doc.strokes[1].style.brush.tipId, chalk);
  for (const Stroke& c : doc.models[0].extremes[0].curves) EXPECT_EQ(c.style.brush.tipId, "");
  // Only the tip is taken off: the rest of each stroke is as it was.
  Stroke expected = before.strokes[0];
  expected.style.brush.tipId.clear();
  EXPECT_EQ(doc.strokes[0], expected);
  EXPECT_EQ(doc.models[0].extremes[0].curves[0].id, before.models[0].extremes[0].curves[0].id);
  EXPECT_EQ(doc.models[0].extremes[0].curves[0].style.brush.kind, BrushKind::Paint);
  // New strokes would name the missing tip: the brush is back on the round tip.
  EXPECT_EQ(ed.brush().style.brush.tipId, "");
  EXPECT_EQ(ed.undoLabel(), "Remove brush tip");
  const Document removed = ed.document();

  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
  EXPECT_EQ(pixelsOf(ed), beforePixels);
  ASSERT_TRUE(ed.redo());
  EXPECT_EQ(ed.document(), removed);
  ASSERT_TRUE(ed.undo());
  EXPECT_EQ(ed.document(), before);
}

TEST(TipEditor, removing_a_tip_that_is_not_there_is_refused) {
  Editor ed;
  ASSERT_TRUE(ed.addBrushTip("grain", tinyPng(5)).ok());
  const Document before = ed.document();
  EXPECT_EQ(ed.removeBrushTip("t42").error(), "no brush tip t42");
  EXPECT_EQ(ed.document(), before);
  EXPECT_EQ(ed.undoLabel(), "Add brush tip");
}

}  // namespace ink
