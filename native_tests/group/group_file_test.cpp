// A named group saved in a project and opened again holds the same control points: saving
// rounds positions and span ends to the file's grid, and the boundary points must survive it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/group/point_selection.hpp"
#include "core/io/project_json.hpp"
#include "native_tests/group/group_drawing.hpp"

namespace ink {
namespace {

// A short wavy curve at awkward coordinates, so every saved value is rounded and the rounding
// of positions (half a thousandth of a px) is a large fraction of its length.
Stroke wavyCurve() {
  std::vector<Vec2> anchors;
  for (int i = 0; i < 16; ++i) anchors.push_back({1234.56789 + 7.123457 * i, 987.654321 + 5.0 * std::sin(i * 0.7)});
  return test::straightCurve("s1", anchors);
}

TEST(GroupFile, a_saved_group_restores_the_same_points_after_reopening) {
  Document doc;
  doc.strokes.push_back(wavyCurve());
  doc.nextId = 2;
  for (std::uint32_t first : {1u, 3u, 10u, 41u}) {
    PointPick pick{{"s1", {}}};
    for (std::uint32_t i = first; i < first + 4; ++i) pick[0].indices.push_back(i);
    PointGroup g;
    g.id = "g" + std::to_string(first);
    g.name = "part";
    g.spans = spansOf(doc.strokes, pick);
    doc.groups = {g};
    LoadResult back = loadProject(saveProject(doc));
    ASSERT_TRUE(back.ok()) << back.error();
    ASSERT_EQ(back.value().groups.size(), 1u);
    EXPECT_EQ(pickOf(back.value().strokes, back.value().groups[0].spans), pick) << "first point " << first;
  }
}

}  // namespace
}  // namespace ink
