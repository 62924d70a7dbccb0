// The render data of a small scripted scene, summarised and compared with a checked-in golden
// file. After an intended change in rendering, rebaseline with INK_REBASELINE=1 and review the
// diff of native_tests/render/golden/*.json like any other change.
#include <gtest/gtest.h>

#include "native_tests/support/drawing_of.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/render/frame_builder.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

using nlohmann::json;

// Rounded to 1/100 px so the summary is stable across compilers but still sees real changes.
json summarise(const Mesh& m) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  std::uint64_t sum = 1469598103934665603ull;
  auto mix = [&](std::int64_t v) { sum = (sum ^ std::uint64_t(v)) * 1099511628211ull; };
  for (const InkVertex& v : m.vertices) {
    lo[0] = std::min(lo[0], double(v.x)), lo[1] = std::min(lo[1], double(v.y));
    hi[0] = std::max(hi[0], double(v.x)), hi[1] = std::max(hi[1], double(v.y));
    for (float f : {v.x, v.y, v.extrudeX, v.extrudeY, v.halfWidth, v.side}) mix(std::llround(double(f) * 100.0));
    mix(v.rgba);
  }
  for (std::uint32_t i : m.indices) mix(i);
  auto r = [](double v) { return std::round(v * 100.0) / 100.0; };
  json box = m.vertices.empty() ? json(nullptr) : json{r(lo[0]), r(lo[1]), r(hi[0]), r(hi[1])};
  std::ostringstream hex;
  hex << std::hex << sum;
  return {{"vertices", m.vertices.size()}, {"indices", m.indices.size()}, {"bounds", box}, {"checksum", hex.str()}};
}

RenderFrame scriptedScene() {
  Document d;
  d.strokes.push_back(test::strokeOf(test::curvePath({20, 40}, 4), {0.1f, 0.1f, 0.12f, 1}));
  d.strokes.push_back(test::strokeOf(test::linePath({10, 200}, {300, 220}, 1, 9, 1.0f, 0.3f), {0.8f, 0.1f, 0.1f, 0.8f}));
  d.strokes.push_back(test::strokeOf(test::dotPath({150, 150}, 7)));
  d.strokes.push_back(test::filledSquare({350, 20}, 120, {0.95f, 0.8f, 0.2f, 1}));
  Stroke hole = test::strokeOf(test::polygonPath({{380, 50}, {440, 60}, {420, 110}}, 1.5f));
  hole.closed = true;
  d.strokes.push_back(hole);
  d.strokes.push_back(test::strokeOf(test::linePath({0, 300}, {200, 300}, 0.4f, 0.4f)));  // a hairline
  Stroke live = test::strokeOf(test::curvePath({40, 350}, 6), {0.1f, 0.3f, 0.9f, 0.6f});
  Overlay o;
  o.lines.push_back({{{340, 10}, {480, 10}, {480, 150}, {340, 150}}, true, 1.0f, {0.1f, 0.45f, 0.95f, 1}, true});
  o.handles.push_back({{340, 10}, 9, HandleShape::Square});
  o.handles.push_back({{480, 150}, 9, HandleShape::Circle});
  o.handles.push_back({{410, 80}, 11, HandleShape::Diamond});
  View v;
  v.zoom = 1.25;
  v.devicePixelRatio = 2;
  v.panX = 15;
  FrameBuilder fb;
  return fb.build(drawingOf(d, 1), &live, o, v);
}

TEST(RenderGolden, scripted_scene_matches_the_checked_in_render_data) {
  RenderFrame f = scriptedScene();
  json commands = json::array();
  for (const DrawCommand& c : f.commands) commands.push_back({int(c.mesh), c.firstIndex, c.indexCount});
  json actual = {{"document", summarise(f.document)},
                 {"live", summarise(f.live)},
                 {"overlay", summarise(f.overlay)},
                 {"commands", commands}};
  const std::string path = std::string(INK_SOURCE_DIR) + "/native_tests/render/golden/scripted_scene.json";
  const char* rebaseline = std::getenv("INK_REBASELINE");
  if (rebaseline && std::string(rebaseline) == "1") {
    std::ofstream(path) << actual.dump(2) << "\n";
    std::cout << "rebaselined " << path << "\n";
  }
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << "no golden file " << path << "; run with INK_REBASELINE=1 to create it";
  std::stringstream text;
  text << in.rdbuf();
  json golden = json::parse(text.str(), nullptr, false);
  ASSERT_FALSE(golden.is_discarded()) << path << " is not JSON";
  EXPECT_EQ(actual, golden) << "render data changed; if intended, rebaseline with INK_REBASELINE=1\nactual:\n"
                            << actual.dump(2) << "\ngolden:\n" << golden.dump(2);
}

}  // namespace
}  // namespace ink
