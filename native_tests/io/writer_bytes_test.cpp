// The writer's bytes are part of the format: files in version control and the autosave's records
// are compared as text, so a faster writer must write exactly what the writer before it wrote.
// The figures below were taken from the writer as it stood before issue 19's speed work
// (5c95f50), natively and in wasm alike, from a 10,000-stroke drawing made of integers only
// (std::mt19937's sequence is fixed by the standard; no distribution, no libm), so the same
// document is built on every platform.
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "core/io/project_json.hpp"
#include "test_png.hpp"

namespace ink {
namespace {

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (char c : text) h = (h ^ std::uint8_t(c)) * 1099511628211ull;
  return h;
}

// Numbers at full double precision, some on the grid, some exactly half a step off it, some
// outside their range or not numbers at all (the writer clamps them); every field of a stroke.
class Drawing {
 public:
  Document make(int strokes, int samples) {
    Document d;
    d.name = "bytes \"test\"\n\xC3\xA9t\xC3\xA9";
    d.paper = {0.98f, 0.97f, float(unit()), 1};
    for (int k = 0; k < strokes; ++k) d.strokes.push_back(stroke(d, k, k % 97 == 0 ? k % 3 : samples));
    d.strokes[1].id = "s\"quoted\\\x01";
    d.tips.push_back({"t1", "dot", test::dotPng(8, 8)});
    return d;
  }

 private:
  double unit() { return double(rng_()) / 4294967296.0; }  // [0, 1), exact
  double odd(double v, int k) {
    switch (k % 211) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return 2e9;
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return std::floor(v) + 0.0005;  // a half step of the 3-decimal grid, as a double
      case 4: return -0.0;
      default: return v;
    }
  }
  Rgba colour() { return {float(unit()), float(unit()), float(unit()), float(0.5 + unit())}; }

  Stroke stroke(Document& d, int k, int samples) {
    Stroke s;
    s.id = d.newStrokeId();
    s.device = Device(k % 3);
    s.closed = k % 5 == 0;
    s.visible = k % 13 != 0;
    s.style.color = colour();
    if (k % 5 == 0) s.style.fill = colour();
    s.style.pressure = {k % 4 != 0, float(unit()), float(1 + 20 * unit()), float(0.2 + 3 * unit()),
                        k % 3 == 0, float(unit())};
    s.fit = {0.25 + 4 * unit(), 30 + 100 * unit(), unit(), k % 17 == 0 ? 2'000'000'000 : int(k % 4)};
    double x = 4000 * unit() - 2000, y = 3000 * unit() - 500, t = 1e6 * unit();
    for (int i = 0; i < samples; ++i) {
      x += 5.4 * unit() - 2.7;
      y += 5.4 * unit() - 2.7;
      t += 1000.0 / 240.0 + unit();
      s.samples.push_back({odd(x, i + k), y, float(1.1 * unit() - 0.05), float(200 * unit() - 100),
                           float(std::round(20 * unit() - 10)), odd(t, i + 2 * k)});
    }
    const int segments = samples == 0 ? 0 : 1 + samples / 10;
    for (int j = 0; j <= 3 * segments; ++j) {
      s.path.points.push_back({odd(x - 3 * j + unit(), j + k), y + 2 * j * unit()});
      s.path.widths.push_back(float(odd(12 * unit(), j + 3 * k)));
      s.path.alphas.push_back(float(1.2 * unit()));
    }
    if (k % 7 == 0) {
      BrushStyle& b = s.style.brush;
      b.kind = k % 14 == 0 ? BrushKind::Air : BrushKind::Paint;
      b.softness = float(unit());
      b.spacing = float(0.01 + unit());
      b.flowRate = float(1 + 100 * unit());
      b.jitter = float(unit());
      b.seed = rng_();
      if (k % 21 == 0) b.tipId = "t1";
      b.tiltTurns = k % 28 == 0;
      b.tiltStretch = k % 35 == 0 ? float(unit()) : 0.0f;
      if (b.kind == BrushKind::Air)
        for (int f = 0; f < 12; ++f) s.flow.push_back(float(unit()));  // unsorted: the writer sorts
      for (int l = 0; l < 2 * samples && k % 3 == 0; ++l) s.lean.push_back(float(2 * unit() - 1));
    }
    return s;
  }

  std::mt19937 rng_{19};
};

}  // namespace

TEST(WriterBytes, a_ten_thousand_stroke_drawing_saves_to_the_very_bytes_the_earlier_writer_wrote) {
  const std::string text = saveProject(Drawing().make(10'000, 200));
  // Formats 8 (trees), 9 (faces), 10 (gas) and 11 (approximate 3D models) changed only the
  // version of a file without any: written as format 10's, 9's, 8's and 7's writers wrote it,
  // the bytes are those pinned before.
  ASSERT_EQ(text.compare(0, 35, R"({"format":"inkbetween","version":11)"), 0);
  std::string earlier = text;
  earlier.replace(33, 2, "10");
  EXPECT_EQ(earlier.size(), 110678477u);
  EXPECT_EQ(fnv1a(earlier), 7448279523949835510u);
  earlier.replace(33, 2, "9");
  EXPECT_EQ(earlier.size(), 110678476u);
  EXPECT_EQ(fnv1a(earlier), 15588469220871015514u);
  earlier[33] = '8';
  EXPECT_EQ(fnv1a(earlier), 15760728146689879233u);
  earlier[33] = '7';
  EXPECT_EQ(fnv1a(earlier), 5109382293597434368u);
  // And the reader gives back what the writer wrote, to the byte.
  LoadResult back = loadProject(text);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_TRUE(saveProject(back.value()) == text);
}

}  // namespace ink
