// The sorting order names curves as the animator knows them: by part and place, not by id.
#include <gtest/gtest.h>

#include <set>

#include "native_tests/studio/studio_script.hpp"

namespace ink {
namespace {

TEST(SortingNames, curves_are_named_by_their_part_and_place_and_loose_ones_by_when_they_were_drawn) {
  Studio s;
  (void)s.resize(800, 600, 1);
  test::TwoExtremes m = test::makeTwoExtremes(s);
  std::optional<SortingOrder> order = s.sortingOrder();
  ASSERT_TRUE(order);
  ASSERT_EQ(order->curves.size(), 2u);
  EXPECT_EQ(order->curves[0].name, "curve 1");
  EXPECT_EQ(order->curves[1].name, "curve 2");
  for (const OrderedCurve& c : order->curves) EXPECT_EQ(c.color.size(), 7u) << c.color;

  // The later-drawn curve goes into a part "arm": it is "arm 1"; the other stays "curve 1".
  Result<std::string> part = s.addPart(m.model, "arm");
  ASSERT_TRUE(part);
  ASSERT_TRUE(test::tap(s, {240, 230}));  // the second line, moved 40 px right in this extreme
  ASSERT_EQ(s.selectionCount(), 1u);
  ASSERT_EQ(s.selectedIds()[0], order->curves[1].id);
  ASSERT_TRUE(s.assignSelectionToPart(part.value()));
  order = s.sortingOrder();
  ASSERT_TRUE(order);
  std::set<std::string> names;
  for (const OrderedCurve& c : order->curves) names.insert(c.name);
  EXPECT_EQ(names, (std::set<std::string>{"curve 1", "arm 1"}));
  // Moving the part's curve to the back renames nothing: names do not follow the order.
  std::string armCurve;
  for (const OrderedCurve& c : order->curves)
    if (c.name == "arm 1") armCurve = c.id;
  ASSERT_TRUE(s.moveCurve(armCurve, 0));
  order = s.sortingOrder();
  for (const OrderedCurve& c : order->curves) EXPECT_EQ(c.name, c.id == armCurve ? "arm 1" : "curve 1");
}

TEST(SortingNames, loose_curves_count_by_when_they_were_drawn_past_nine_and_swatches_are_exact_hex) {
  Studio s;
  (void)s.resize(800, 600, 1);
  // Twelve lines: ids run past one digit, so "s10" must come after "s9", not after "s1".
  for (int i = 0; i < 12; ++i) ASSERT_TRUE(test::drawLine(s, {100, 40.0 + 40 * i}, {300, 40.0 + 40 * i}));
  (void)s.selectAll();
  ASSERT_TRUE(s.createModel("lines", true));
  (void)s.setTool("select");
  ASSERT_TRUE(test::tap(s, {200, 40.0 + 40 * 11}));  // the last line drawn
  ASSERT_TRUE(s.setSelectionColour(1.0, 0.5, 0.0, 1.0));
  ASSERT_TRUE(s.moveCurve(s.selectedIds()[0], 0));  // to the back: names do not follow the order
  std::optional<SortingOrder> order = s.sortingOrder();
  ASSERT_TRUE(order);
  ASSERT_EQ(order->curves.size(), 12u);
  EXPECT_EQ(order->curves[0].name, "curve 12");
  EXPECT_EQ(order->curves[0].color, "#ff8000");  // 0.5 rounds to 128
  std::set<std::string> names;
  for (const OrderedCurve& c : order->curves) names.insert(c.name);
  EXPECT_EQ(names.size(), 12u);
  EXPECT_EQ(order->curves[1].name, "curve 1");
  EXPECT_EQ(order->curves[11].name, "curve 11");
}

}  // namespace
}  // namespace ink
