// Format 3 round trips: brushes, flow, brush tips, point groups (sketch layer and model),
// deformation settings, group angles and their tracks come back as saved.
#include <gtest/gtest.h>

#include "core/io/file_quantities.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"
#include "test_png.hpp"

namespace ink {

TEST(Level3RoundTrip, a_document_with_every_format_3_field_comes_back_equal) {
  Document doc = test::levelThreeDocument();
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), doc);
}

TEST(Level3RoundTrip, the_fixture_really_holds_what_format_3_adds) {
  Document doc = test::levelThreeDocument();
  ASSERT_EQ(doc.tips.size(), 2u);
  for (const BrushTip& t : doc.tips) EXPECT_GT(t.width, 0) << t.id << ": " << t.name;  // makeTip took it
  bool paint = false, air = false, tip = false, flow = false;
  for (const Stroke& s : doc.strokes) {
    paint |= s.style.brush.kind == BrushKind::Paint;
    air |= s.style.brush.kind == BrushKind::Air;
    tip |= !s.style.brush.tipId.empty();
    flow |= !s.flow.empty();
  }
  EXPECT_TRUE(paint && air && tip && flow);
  EXPECT_FALSE(doc.groups.empty());
  EXPECT_FALSE(doc.groups[1].parentId.empty());
  EXPECT_FALSE(doc.models[0].groups.empty());
  EXPECT_NE(doc.deform, DeformSettings{});
  EXPECT_FALSE(io::fieldsOf(doc.scene.instances[0]).groupAngles.empty());
}

TEST(Level3RoundTrip, loaded_tips_are_decoded_and_keep_their_png_bytes) {
  Document doc = test::levelThreeDocument();
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  const BrushTip& big = back.value().tips[1];
  EXPECT_EQ(big.png, test::dotPng(16, 16));
  EXPECT_EQ(big.width, 16);
  EXPECT_EQ(big.height, 16);
  ASSERT_EQ(big.rgba.size(), 16u * 16u * 4u);
  EXPECT_EQ(big.rgba[(8 * 16 + 8) * 4 + 3], doc.tips[1].rgba[(8 * 16 + 8) * 4 + 3]);
}

TEST(Level3RoundTrip, solid_line_strokes_write_no_brush_and_no_flow) {
  std::string text = saveProject(test::modelDocument());
  EXPECT_EQ(text.find("\"brush\""), std::string::npos);
  EXPECT_EQ(text.find("\"flow\""), std::string::npos);
  EXPECT_EQ(text.find("\"groupAngles\""), std::string::npos);
  // A brush whose only difference from the solid line is below the file grid is not written.
  Document doc = test::modelDocument();
  doc.strokes[0].style.brush.softness = 1e-7f;
  std::string tiny = saveProject(doc);
  EXPECT_EQ(tiny, text);
  LoadResult back = loadProject(tiny);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().strokes[0].style.brush, BrushStyle{});
}

TEST(Level3RoundTrip, values_off_the_grid_or_out_of_order_come_back_as_the_file_holds_them) {
  Document doc = test::levelThreeDocument();
  doc.strokes[1].style.brush.softness = 0.123456f;
  doc.strokes[1].style.brush.spacing = 50;  // beyond 10: clamped, never refused on load
  doc.strokes[2].flow = {0.5f, 0.25f, 0.7500004f};
  doc.groups[0].spans[0] = {"s1", 0.9, 0.1};
  doc.groups[0].anchor = {1.00004, -2.0000001};
  doc.deform = {40, 0, 100, true, -3};
  setInstanceValue(doc.scene.instances[0], "group:g27", 10.0004);
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), io::onFileGrid(doc));
  const Document& d = back.value();
  EXPECT_EQ(d.strokes[1].style.brush.softness, 0.1235f);
  EXPECT_EQ(d.strokes[1].style.brush.spacing, 10.0f);
  EXPECT_EQ(d.strokes[2].flow, (std::vector<float>{0.25f, 0.5f, 0.75f}));
  EXPECT_EQ(d.groups[0].spans[0].from, 0.1);
  EXPECT_EQ(d.groups[0].spans[0].to, 0.9);
  EXPECT_EQ(d.deform, (DeformSettings{32, 1, 64, true, 0}));
  EXPECT_EQ(*instanceValue(d.scene.instances[0], "group:g27"), 10.0);
}

TEST(Level3RoundTrip, a_spacing_at_or_below_the_lower_bound_saves_and_loads) {
  // The file holds spacing as a float: 0.005 reads back as 0.005f, not exactly the double 0.005.
  for (float spacing : {0.005f, 0.001f, 0.0f}) {
    Document doc = test::levelThreeDocument();
    doc.strokes[1].style.brush.spacing = spacing;
    LoadResult back = loadProject(saveProject(doc));
    ASSERT_TRUE(back.ok()) << spacing << ": " << back.error();
    EXPECT_EQ(back.value().strokes[1].style.brush.spacing, 0.005f) << spacing;
    EXPECT_EQ(back.value(), io::onFileGrid(doc)) << spacing;
  }
}

TEST(Level3RoundTrip, next_id_is_raised_past_group_and_tip_ids) {
  Document doc = test::levelThreeDocument();
  doc.nextId = 1;
  doc.groups[2].id = "g500";
  doc.groups[2].parentId = "g25";
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().nextId, 501u);
  doc.tips[0].id = "t900";
  for (Stroke& s : doc.strokes)
    if (s.style.brush.tipId == "t19") s.style.brush.tipId = "t900";
  LoadResult tips = loadProject(saveProject(doc));
  ASSERT_TRUE(tips.ok()) << tips.error();
  EXPECT_EQ(tips.value().nextId, 901u);
}

TEST(Level3RoundTrip, saving_a_loaded_format_3_file_gives_the_same_text) {
  std::string text = saveProject(test::levelThreeDocument());
  LoadResult back = loadProject(text);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(saveProject(back.value()), text);
}

}  // namespace ink
