#include "core/render/drawing_view.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/render/frame_builder.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

std::vector<Stroke> lines(int n, double y0) {
  std::vector<Stroke> out;
  for (int i = 0; i < n; ++i) {
    Stroke s = test::strokeOf(test::linePath({0, y0 + 20.0 * i}, {100, y0 + 20.0 * i}, 4, 4));
    s.id = "s" + std::to_string(i);
    out.push_back(s);
  }
  return out;
}

DrawingView viewOf(StrokeRuns runs, std::uint64_t revision, float hiddenOpacity = 0) {
  DrawingView v;
  v.strokes = runs;
  v.revision = revision;
  v.hiddenOpacity = hiddenOpacity;
  return v;
}

std::uint32_t largestAlpha(const Mesh& m) {
  std::uint32_t a = 0;
  for (const InkVertex& v : m.vertices) a = std::max(a, v.rgba >> 24);
  return a;
}

}  // namespace

TEST(StrokeRuns, read_several_runs_as_one_sequence_back_to_front) {
  const std::vector<Stroke> under = lines(2, 0), over = lines(3, 100);
  StrokeRuns runs;
  runs.add(under);
  runs.add(std::span<const Stroke>());  // an empty run adds nothing
  runs.add(over);
  ASSERT_EQ(runs.size(), 5u);
  EXPECT_EQ(&runs[0], &under[0]);
  EXPECT_EQ(&runs[1], &under[1]);
  EXPECT_EQ(&runs[2], &over[0]);
  EXPECT_EQ(&runs[4], &over[2]);
  EXPECT_TRUE(StrokeRuns().empty());
}

TEST(DrawingView, runs_render_as_their_strokes_would_in_one_drawing) {
  const std::vector<Stroke> under = lines(3, 0), over = lines(4, 200);
  std::vector<Stroke> all = under;
  all.insert(all.end(), over.begin(), over.end());
  StrokeRuns two;
  two.add(under);
  two.add(over);
  FrameBuilder a, b;
  const Mesh& split = a.build(viewOf(two, 1), nullptr, Overlay{}, View{}).document;
  const Mesh& whole = b.build(viewOf(StrokeRuns(all), 1), nullptr, Overlay{}, View{}).document;
  EXPECT_EQ(split.vertices.size(), whole.vertices.size());
  EXPECT_EQ(split.indices, whole.indices);
}

TEST(DrawingView, a_hidden_curve_is_left_out_or_drawn_faint_as_the_view_says) {
  std::vector<Stroke> drawing = lines(3, 0);
  FrameBuilder shown;
  const std::size_t allVertices =
      shown.build(viewOf(StrokeRuns(drawing), 1), nullptr, Overlay{}, View{}).document.vertices.size();
  drawing[1].visible = false;
  FrameBuilder hidden, faint;
  const Mesh& without = hidden.build(viewOf(StrokeRuns(drawing), 1), nullptr, Overlay{}, View{}).document;
  EXPECT_LT(without.vertices.size(), allVertices);
  EXPECT_GT(without.vertices.size(), 0u);
  const Mesh& faded = faint.build(viewOf(StrokeRuns(drawing), 1, 0.15f), nullptr, Overlay{}, View{}).document;
  EXPECT_EQ(faded.vertices.size(), allVertices);
  // Only the hidden curve is faint: the others keep their full opacity.
  std::vector<Stroke> onlyHidden = {drawing[1]};
  FrameBuilder alone;
  const Mesh& ghost = alone.build(viewOf(StrokeRuns(onlyHidden), 1, 0.15f), nullptr, Overlay{}, View{}).document;
  EXPECT_LE(largestAlpha(ghost), std::uint32_t(0.15f * 255 + 1));
  EXPECT_EQ(largestAlpha(faded), 255u);
  EXPECT_FALSE(drawing[1].visible) << "the view's strokes are never changed";
}

TEST(DrawingView, the_view_is_looked_at_again_only_when_its_revision_moves) {
  std::vector<Stroke> drawing = lines(5, 0);
  FrameBuilder fb;
  const std::uint64_t g = fb.build(viewOf(StrokeRuns(drawing), 7), nullptr, Overlay{}, View{}).document.generation;
  drawing.pop_back();  // changed without a new revision: a caller's mistake, but nothing is read
  EXPECT_EQ(fb.build(viewOf(StrokeRuns(drawing), 7), nullptr, Overlay{}, View{}).document.generation, g);
  EXPECT_NE(fb.build(viewOf(StrokeRuns(drawing), 8), nullptr, Overlay{}, View{}).document.generation, g);
}

}  // namespace ink
