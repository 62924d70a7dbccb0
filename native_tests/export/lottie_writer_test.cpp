// Lottie of an animation: one shape layer a frame, fed frame by frame.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/export/lottie_writer.hpp"
#include "native_tests/export/export_fixtures.hpp"
#include "native_tests/render/render_fixtures.hpp"

namespace ink {
namespace {

using nlohmann::json;

// Frame k of a small animation: k + 1 lines (one of them hidden from frame 2), a filled square.
std::vector<Stroke> frameStrokes(int k) {
  std::vector<Stroke> s{test::filledSquare({300, 100}, 200, {0, 1, 0, 0.5f})};
  for (int i = 0; i <= k; ++i)
    s.push_back(test::strokeOf(test::linePath({100, 100.0 + 40 * i}, {250, 120.0 + 40 * i}, 4, 4), {1, 0, 0, 1}));
  if (k >= 2) s.back().visible = false;
  return s;
}

std::string threeFrames(const CameraOutput& output) {
  LottieWriter w;
  EXPECT_TRUE(w.begin(output, {1, 1, 1, 1}, 24, 3).ok());
  for (int k = 0; k < 3; ++k) {
    const std::vector<Stroke> strokes = frameStrokes(k);
    EXPECT_TRUE(w.addFrame(test::viewOf(strokes)).ok());
  }
  Result<std::string> r = w.finish();
  EXPECT_TRUE(r.ok()) << r.error();
  return r.valueOr("");
}

}  // namespace

TEST(LottieWriter, has_the_rate_length_and_size_and_parses_as_json) {
  const std::string text = threeFrames({1920, 1080});
  const json j = json::parse(text);  // throws, failing the test, unless valid JSON
  EXPECT_EQ(j["fr"], 24);
  EXPECT_EQ(j["ip"], 0);
  EXPECT_EQ(j["op"], 3);
  EXPECT_EQ(j["w"], 1920);
  EXPECT_EQ(j["h"], 1080);
  EXPECT_TRUE(j["v"].is_string());
  EXPECT_TRUE(j["assets"].empty()) << "no precomps";
}

TEST(LottieWriter, one_layer_a_frame_with_one_group_per_visible_stroke_over_the_paper) {
  const json j = json::parse(threeFrames({1280, 720}));
  const json& layers = j["layers"];
  ASSERT_EQ(layers.size(), 4u) << "three frames and the paper";
  for (int k = 0; k < 3; ++k) {
    const json& l = layers[k];
    EXPECT_EQ(l["ty"], 4) << "a shape layer";
    EXPECT_EQ(l["ip"], k);
    EXPECT_EQ(l["op"], k + 1);
    const std::size_t visible = k >= 2 ? 1 + k : 2 + k;  // the square and the lines shown
    EXPECT_EQ(l["shapes"].size(), visible) << "frame " << k;
  }
  const json& paper = layers[3];
  EXPECT_EQ(paper["ty"], 1) << "a solid layer";
  EXPECT_EQ(paper["sc"], "#ffffff");
  EXPECT_EQ(paper["sw"], 1280);
  EXPECT_EQ(paper["ip"], 0);
  EXPECT_EQ(paper["op"], 3);
  CameraOutput clear{1280, 720};
  clear.background = OutputBackground::Transparent;
  EXPECT_EQ(json::parse(threeFrames(clear))["layers"].size(), 3u) << "no paper when transparent";
}

TEST(LottieWriter, a_stroke_is_its_line_over_its_fill_as_polygon_paths_with_fills) {
  const json j = json::parse(threeFrames({1280, 720}));
  // Lottie lists the top-most shape first: the square, drawn first, is the last group.
  const json& square = j["layers"][0]["shapes"].back();
  ASSERT_EQ(square["ty"], "gr");
  const json& items = square["it"];
  ASSERT_EQ(items.size(), 3u) << "line, fill, transform";
  EXPECT_EQ(items[0]["nm"], "line");
  EXPECT_EQ(items[1]["nm"], "fill");
  EXPECT_EQ(items[2]["ty"], "tr");
  const json& fillItems = items[1]["it"];
  const json& path = fillItems[0];
  ASSERT_EQ(path["ty"], "sh");
  const json& k = path["ks"]["k"];
  EXPECT_TRUE(k["c"].get<bool>());
  ASSERT_EQ(k["v"].size(), k["i"].size());
  ASSERT_EQ(k["v"].size(), k["o"].size());
  for (const json& t : k["i"]) EXPECT_EQ(t, json::array({0, 0})) << "polygons: zero tangents";
  double minX = 1e9, maxX = -1e9;
  for (const json& v : k["v"]) minX = std::min(minX, v[0].get<double>()), maxX = std::max(maxX, v[0].get<double>());
  EXPECT_NEAR(minX, 300, 0.006);
  EXPECT_NEAR(maxX, 500, 0.006);
  const json& fill = fillItems[fillItems.size() - 2];  // then its transform
  ASSERT_EQ(fill["ty"], "fl");
  EXPECT_EQ(fill["c"]["k"], json::array({0, 1, 0, 1}));
  EXPECT_EQ(fill["o"]["k"], 50) << "opacity 0..100";
  EXPECT_EQ(fill["r"], 2) << "a fill is even-odd";
  const json& lineItems = items[0]["it"];
  EXPECT_EQ(lineItems[lineItems.size() - 2]["r"], 1) << "an outline is nonzero";
}

TEST(LottieWriter, brush_dabs_are_circles) {
  Stroke s = test::strokeOf(test::linePath({400, 300}, {700, 300}, 12, 12), {0, 0, 1, 0.5f});
  s.style.brush.kind = BrushKind::Air;
  const std::vector<Stroke> strokes{s};
  LottieWriter w;
  ASSERT_TRUE(w.begin({1280, 720}, {1, 1, 1, 1}, 12, 1).ok());
  ASSERT_TRUE(w.addFrame(test::viewOf(strokes)).ok());
  const json j = json::parse(w.finish().value());
  const json& dabs = j["layers"][0]["shapes"][0]["it"][0];
  EXPECT_EQ(dabs["nm"], "dabs");
  ASSERT_GT(dabs["it"].size(), 10u);
  const json& first = dabs["it"][0]["it"];
  EXPECT_EQ(first[0]["ty"], "el");
  EXPECT_EQ(first[0]["s"]["k"], json::array({12, 12}));
  EXPECT_EQ(first[1]["o"]["k"], 50);
}

TEST(LottieWriter, hard_paint_dabs_are_one_union_and_soft_dabs_radial_gradients) {
  Stroke s = test::strokeOf(test::linePath({400, 300}, {700, 300}, 12, 12), {0, 0, 1, 0.5f});
  s.style.brush.kind = BrushKind::Paint;
  std::vector<Stroke> strokes{s};
  auto dabsOf = [&] {
    LottieWriter w;
    EXPECT_TRUE(w.begin({1280, 720}, {1, 1, 1, 1}, 12, 1).ok());
    EXPECT_TRUE(w.addFrame(test::viewOf(strokes)).ok());
    return json::parse(w.finish().value())["layers"][0]["shapes"][0]["it"][0]["it"];
  };
  const json hard = dabsOf();
  EXPECT_EQ(hard[0]["ty"], "el");
  const json& union_ = hard[hard.size() - 2];
  EXPECT_EQ(union_["ty"], "fl") << "every circle under one fill: overlaps cover once";
  EXPECT_EQ(union_["o"]["k"], 50);
  strokes[0].style.brush.softness = 0.5f;
  const json soft = dabsOf();
  EXPECT_EQ(soft.back()["o"]["k"], 50) << "the group at the paint's opacity";
  const json& gradient = soft[0]["it"][1];
  ASSERT_EQ(gradient["ty"], "gf");
  EXPECT_EQ(gradient["t"], 2) << "radial";
  EXPECT_EQ(gradient["g"]["p"], 5);
  const json& stops = gradient["g"]["k"]["k"];
  ASSERT_EQ(stops.size(), 5u * 4 + 5u * 2) << "five colour stops, then five opacity stops";
  EXPECT_EQ(stops[0], 0.5) << "covered to half the radius";
  EXPECT_EQ(stops[21], 1);
  EXPECT_EQ(stops[29], 0);
}

TEST(LottieWriter, is_fed_in_order_and_refuses_what_does_not_fit) {
  LottieWriter w;
  EXPECT_EQ(w.addFrame(test::viewOf({})).error(), "no Lottie export under way");
  EXPECT_FALSE(w.finish().ok());
  EXPECT_FALSE(w.begin({1280, 720}, {}, 0, 10).ok());
  EXPECT_FALSE(w.begin({1280, 720}, {}, 24, 0).ok());
  ASSERT_TRUE(w.begin({1280, 720}, {}, 24, 2).ok());
  ASSERT_TRUE(w.addFrame(test::viewOf({})).ok());
  EXPECT_EQ(w.finish().error(), "the export has 1 of 2 frames: add the rest first");
  ASSERT_TRUE(w.addFrame(test::viewOf({})).ok());
  EXPECT_FALSE(w.addFrame(test::viewOf({})).ok()) << "past the last frame";
  EXPECT_TRUE(w.finish().ok());
  EXPECT_FALSE(w.begun()) << "finished: empty again";
}

TEST(LottieWriter, the_same_animation_gives_the_same_bytes) {
  EXPECT_EQ(threeFrames({1920, 1080}), threeFrames({1920, 1080}));
}

}  // namespace ink
