// The search kept for a stroke being drawn (OversketchSearch, asked after every batch) decides
// at every length exactly as a search made afresh for the samples so far.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/editor/oversketch.hpp"
#include "native_tests/editor/oversketch_script.hpp"

namespace ink {

using namespace ink::test;

namespace {

bool same(const std::optional<OversketchMatch>& a, const std::optional<OversketchMatch>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return a->strokeIndex == b->strokeIndex && a->kind == b->kind && a->reversed == b->reversed &&
         a->fromArc == b->fromArc && a->toArc == b->toArc && a->reach == b->reach;
}

}  // namespace

TEST(OversketchSearch, a_stroke_growing_sample_by_sample_matches_as_a_fresh_search_at_every_length) {
  Editor ed;
  // Old strokes about the new one's pen-down: one it runs along, one it leaves from the end of, a
  // small closed one, a circle, and others it never reaches.
  drawScene(ed, handLine({100, 200}, {400, 200}, 3));
  drawScene(ed, handLine({40, 205}, {178, 203}, -2));
  drawScene(ed, arcSamples({190, 215}, 12, 0, 360));
  drawScene(ed, arcSamples({260, 260}, 70, 0, 360, 1));
  for (int k = 0; k < 6; ++k) drawScene(ed, handLine({100.0 + 60 * k, 320}, {130.0 + 60 * k, 340}));
  const std::vector<Stroke>& strokes = ed.document().strokes;
  std::vector<StrokeExtent> extents;
  for (const Stroke& s : strokes) extents.push_back(extentOf(s));
  StrokeStyle style = strokes.front().style;
  std::vector<std::vector<Sample>> drawn = {handLine({180, 202}, {330, 203}, 2), handLine({178, 203}, {260, 240}),
                                            arcSamples({260, 260}, 71, 20, 140)};
  int matched = 0;
  for (const std::vector<Sample>& full : drawn) {
    std::vector<Sample> growing;
    OversketchSearch search(strokes, extents, Vec2{full[0].x, full[0].y}, style, 1.0);
    for (const Sample& s : full) {
      growing.push_back(s);
      const std::optional<OversketchMatch> kept = search.match(growing);
      const std::vector<Sample> copy = growing;
      const std::optional<OversketchMatch> fresh = findOversketch(strokes, extents, DrawnStroke{copy, style, 1.0});
      ASSERT_TRUE(same(kept, fresh)) << "after " << growing.size() << " samples";
      matched += kept.has_value();
    }
  }
  EXPECT_GT(matched, 20);  // the decisions compared include matches, not only misses
}

}  // namespace ink
