#include "io_fixtures.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <tuple>
#include <sstream>

#include "core/io/project_json.hpp"
#include "test_png.hpp"

namespace ink::test {

namespace {
// The example files under native_tests/data were written when the fitter was version 1, and a
// stroke keeps the version that made its curve.
constexpr int kExampleFitter = 1;

Stroke penStroke() {
  Stroke s;
  s.fit.fitterVersion = kExampleFitter;
  s.id = "s1";
  s.device = Device::Pen;
  for (int i = 0; i < 10; ++i)
    // Binary fractions with few decimals, so every value is already on the file grid.
    s.samples.push_back({10.5 + i * 3.25, 20.125 - i * 1.5, 0.25f + 0.0625f * float(i), -12.5f,
                         33.0f, i * 4.125});
  s.fit = {0.75, 60.5, 0.3, 1};
  s.path.points = {{10.5, 20.125}, {14, 19}, {18.25, 17.5}, {22, 16}, {26.125, 14.5}, {30, 13}, {39.75, 6.625}};
  s.path.widths = {1.5f, 2.25f, 3.125f, 4.0f, 4.5f, 3.75f, 2.0f};
  s.path.alphas = {1.0f, 0.95f, 0.9f, 0.85f, 0.8f, 0.75f, 0.7f};
  s.style.color = {0.2f, 0.1f, 0.05f, 0.9f};
  s.style.pressure = {true, 0.75f, 8.5f, 1.6f, true, 0.35f};
  return s;
}

Stroke dot() {
  Stroke s;
  s.fit.fitterVersion = kExampleFitter;
  s.id = "s2";
  s.samples = {{100, 200, 0.5f, 0, 0, 0}};
  s.path.points = {{100, 200}};
  s.path.widths = {3.5f};
  s.path.alphas = {1};
  return s;
}

Stroke closedFilledMouseStroke() {
  Stroke s;
  s.fit.fitterVersion = kExampleFitter;
  s.id = "outline-of-the-head";
  s.device = Device::Mouse;
  s.closed = true;
  s.style.fill = Rgba{0.98f, 0.8f, 0.6f, 1};
  s.style.pressure.enabled = false;
  s.path.points = {{0, 0}, {50, -20}, {100, 20}, {100, 60}, {60, 110}, {-10, 70}, {0, 0}};
  s.path.widths.assign(7, 6.0f);
  s.path.alphas.assign(7, 1.0f);
  for (int i = 0; i < 8; ++i) s.samples.push_back({i * 12.5, -i * 0.5, 0.5f, 0, 0, i * 16.5});
  return s;
}

Stroke touchStrokeWithoutSamples() {
  Stroke s;
  s.fit.fitterVersion = kExampleFitter;
  s.id = "s7";
  s.device = Device::Touch;
  s.path.points = {{-1e9, 1e9}, {-5.5, 3}, {7, 8}, {1e9, -1e9}};
  s.path.widths = {0, 10000, 0.001f, 2};
  s.path.alphas = {0, 0.0001f, 1, 0.5f};
  return s;
}
}  // namespace

Document everyFieldDocument() {
  Document d;
  d.name = "Walk cycle \xE2\x80\x94 key 1 \"left\" \\ tab\t";
  d.paper = {0.96f, 0.94f, 0.88f, 1};
  d.strokes = {penStroke(), dot(), closedFilledMouseStroke(), touchStrokeWithoutSamples()};
  d.nextId = 9;
  return d;
}

namespace {
// A curve of `segments` cubic segments (0: a dot) with binary-fraction coordinates.
Stroke curve(const std::string& id, int segments, double x, double y, bool visible = true) {
  Stroke s;
  s.fit.fitterVersion = kExampleFitter;
  s.id = id;
  s.visible = visible;
  for (int i = 0; i <= 3 * segments; ++i) {
    s.path.points.push_back({x + 4.5 * i, y - 1.25 * i * (i % 2)});
    s.path.widths.push_back(1.5f + 0.25f * float(i));
    s.path.alphas.push_back(1.0f - 0.125f * float(i % 4));
  }
  s.samples = {{x, y, 0.5f, 0, 0, 0}, {x + 1, y + 1, 0.75f, 10, -5, 8.5}};
  return s;
}

Key key(double frame, double value, KeyInterpolation how, double t = 0, double c = 0, double b = 0) {
  return Key{frame, value, how, t, c, b};
}
}  // namespace

Document modelDocument() {
  Document d;
  d.name = "head turn";
  d.strokes = {penStroke()};

  DocumentModel head = makeDocumentModel("m2", "head");
  head.blend = BlendMode::Smooth;
  head.channels.push_back({"c3", "smile", ChannelKind::Custom, 0, 1, 0.25});
  head.channels.push_back({"c4", "jaw", ChannelKind::Custom, -1, 1, 0});
  head.parts = {{"p5", "face", {"s10", "s11"}}, {"p6", "eyes", {"s12"}}};
  head.extremes.push_back({"e7", {0, 0, 0, 0}, {curve("s10", 1, 10, 10), curve("s11", 0, 20, 20), curve("s12", 2, 30, 30, false)}});
  head.extremes.push_back({"e8", {90, 0, 0.5, 0}, {curve("s12", 1, 35, 30), curve("s10", 3, 12, 10), curve("s11", 0, 22, 20, false)}});
  head.extremes.push_back({"e9", {0, 30, 1, -0.5}, {curve("s11", 1, 21, 24), curve("s12", 2, 30, 33), curve("s10", 2, 10, 14)}});

  DocumentModel ball = makeDocumentModel("m13", "ball");
  ball.extremes.push_back({"e14", {0, 0}, {curve("s15", 4, 100, 100)}});
  d.models = {head, ball};

  d.scene.instances.push_back({"i16", "m2", {100, 200.5, 50}, {30, -10, 5.25}, {{"channel:c3", 0.75}, {"channel:c4", -0.125}}});
  d.scene.instances.push_back({"i17", "m13", {-40, 0, 400}, {}, {}});
  d.scene.camera = {{0, 0, -1200}, {5, 0, 0}, 1.5};

  d.timeline.fps = 25;
  d.timeline.frameCount = 120;
  using K = KeyInterpolation;
  d.timeline.tracks.push_back({{"i16", "yaw"}, {key(0, 0, K::Linear), key(12, 90, K::EaseInOut), key(24, 180, K::Hold),
                                                key(36, 270, K::KochanekBartels, 0.5, -0.25, 1), key(48.5, 360, K::KochanekBartels)}});
  d.timeline.tracks.push_back({{"i16", "channel:c3"}, {key(0, 0, K::KochanekBartels, -1, 1, -0.5), key(30, 1, K::KochanekBartels, 0, 0.75, 0)}});
  d.timeline.tracks.push_back({{"camera", "zoom"}, {key(0, 1, K::EaseInOut), key(100, 2.5, K::Linear)}});
  d.timeline.tracks.push_back({{"camera", "position.x"}, {key(10, -50.25, K::Hold)}});
  d.timeline.tracks.push_back({{"i17", "position.y"}, {}});
  d.nextId = 18;
  return d;
}

Document levelThreeDocument() {
  Document d = modelDocument();
  d.name = "head turn, painted";
  for (auto [id, name, side] : {std::tuple{"t19", "chalk", 6}, std::tuple{"t20", "spatter \xE2\x80\x94 big", 16}}) {
    Result<BrushTip> tip = makeTip(id, name, dotPng(side, side));
    d.tips.push_back(tip.ok() ? tip.value() : BrushTip{id, tip.error(), {}, 0, 0, {}});  // a failed tip shows why
  }

  Stroke paint = curve("s21", 2, 50, 60);
  paint.style.brush = {BrushKind::Paint, 0.5f, 0.125f, 20, 0.25f, 4'000'000'000u, "t19"};
  Stroke air = curve("s22", 1, 70, 80);
  air.style.brush = {BrushKind::Air, 1, 0.5f, 37.5f, 0, 7, ""};
  air.flow = {0, 0.0625f, 0.0625f, 0.333333f, 1};
  Stroke soft = curve("s23", 0, 5, 5);
  soft.style.brush.softness = 0.75f;  // a solid line with one setting changed still writes its brush
  d.strokes.push_back(paint);
  d.strokes.push_back(air);
  d.strokes.push_back(soft);
  d.models[0].extremes[1].curves[1].style.brush = {BrushKind::Paint, 0, 1.5f, 20, 0, 3, "t20"};

  d.groups.push_back({"g24", "arm", {{"s1", 0, 0.5}, {"s21", 0.25, 1}}, "", {10.5, 20.125}});
  d.groups.push_back({"g25", "hand", {{"s1", 0.5, 0.75}}, "g24", {30, 13}});
  d.groups.push_back({"g26", "finger", {{"s1", 0.7, 0.7}}, "g25", {-3.5, 2}});
  d.models[0].groups.push_back({"g27", "jaw", {{"s10", 0, 1}, {"s11", 0.123456, 0.5}}, "", {12, 10}});
  d.models[0].groups.push_back({"g28", "chin", {{"s12", 0.25, 0.75}}, "g27", {14, 22}});
  d.deform = {12, 6, 16, false, 42.5};
  d.scene.instances[0].values.insert(d.scene.instances[0].values.end(), {{"group:g27", 15.5}, {"group:g28", -30}});
  d.timeline.tracks.push_back({{"i16", "group:g28"}, {key(0, 0, KeyInterpolation::Linear), key(24, 45, KeyInterpolation::EaseInOut)}});
  d.nextId = 29;
  return d;
}

Document syntheticDocument(int strokes, int samples, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Document d;
  d.name = "synthetic";
  for (int k = 0; k < strokes; ++k) {
    Stroke s;
    s.id = d.newStrokeId();
    double x = 1920 * unit(rng), y = 1080 * unit(rng), heading = 6.283 * unit(rng), t = 0;
    for (int i = 0; i < samples; ++i) {
      heading += 0.2 * (unit(rng) - 0.5);
      x += 2.7 * std::cos(heading);
      y += 2.7 * std::sin(heading);
      t += 4.0 + 0.37 * unit(rng);
      float p = float(0.3 + 0.6 * std::sin(3.14159 * i / samples));
      s.samples.push_back({x, y, p, float(20 * unit(rng) - 10), float(20 * unit(rng) - 10), t});
    }
    // About 20 segments: every 10th sample is a joint, with control points between them.
    const int segments = std::max(1, samples / 10);
    for (int j = 0; j <= 3 * segments; ++j) {
      const Sample& at = s.samples[std::size_t(std::min(samples - 1, j * samples / (3 * segments)))];
      s.path.points.push_back({at.x + 0.3 * unit(rng), at.y - 0.3 * unit(rng)});
      s.path.widths.push_back(s.style.pressure.width(at.pressure));
      s.path.alphas.push_back(1.0f);
    }
    d.strokes.push_back(std::move(s));
  }
  return d;
}

Document withFlowAsTicks(Document doc) {
  auto ticks = [](Stroke& s) {
    if (!s.flow.empty()) s.flow.insert(s.flow.begin(), s.flow.front());
  };
  for (Stroke& s : doc.strokes) ticks(s);
  for (DocumentModel& m : doc.models)
    for (Extreme& e : m.extremes)
      for (Stroke& c : e.curves) ticks(c);
  return doc;
}

std::string currentHeader() {
  return R"({"format":"inkbetween","version":)" + std::to_string(kFormatVersion) + ",";
}

std::string readTestFile(const std::string& name) {
  std::ifstream in(std::string(INK_SOURCE_DIR) + "/native_tests/io/files/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace ink::test
