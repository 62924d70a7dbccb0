// The recorded freehand corpus (native_tests/support/corpus.hpp) through oversketch: strokes
// drawn beside one another, or traced beside a copy of themselves, are never eaten; a stretch
// drawn along one of them corrects it.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/editor/editor.hpp"
#include "core/editor/stroke_geometry.hpp"
#include "native_tests/editor/oversketch_script.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

using namespace ink::test;

namespace {

Box boxOf(const std::vector<Sample>& s) {
  Box b;
  for (const Sample& x : s) b.add(Vec2{x.x, x.y});
  return b;
}

// The human-drawn corpus strokes, each moved to start at `origin`'s box corner.
std::vector<std::vector<Sample>> corpusAt(Vec2 origin) {
  std::vector<std::vector<Sample>> out;
  for (const std::string& name : drawnStrokeNames()) {
    const std::vector<Sample>& s = corpus().at(name);
    out.push_back(shifted(s, origin - boxOf(s).min));
  }
  return out;
}

}  // namespace

TEST(OversketchCorpus, corpus_strokes_drawn_side_by_side_are_never_eaten) {
  for (double zoom : {0.5, 1.0, 2.0}) {
    Editor ed;
    setZoom(ed, zoom);
    // Each stroke overlapping the one before by a third of its box, as strokes of a drawing do.
    double x = 0;
    std::size_t n = 0;
    for (const std::vector<Sample>& s : corpusAt({0, 0})) {
      Box b = boxOf(s);
      drawScene(ed, shifted(s, {x, 0}));
      x += b.size().x * 0.66;
      ++n;
      ASSERT_EQ(ed.document().strokes.size(), n) << "zoom " << zoom;
    }
  }
}

TEST(OversketchCorpus, a_corpus_stroke_traced_beside_itself_is_a_second_stroke) {
  // A whole stroke drawn again a few px beside itself is a second line (hatching, a double
  // line), not a redraw, at every offset and in either direction.
  for (Vec2 d : {Vec2{2, 0}, Vec2{0, 3}, Vec2{3, 3}, Vec2{8, 0}}) {
    for (bool backwards : {false, true}) {
      for (const std::vector<Sample>& s : corpusAt({0, 0})) {
        Editor ed;
        drawScene(ed, s);
        Stroke first = ed.document().strokes.at(0);
        std::vector<Sample> again = shifted(s, d);
        if (backwards) std::reverse(again.begin(), again.end());
        for (std::size_t i = 0; i < again.size(); ++i) again[i].time = 4.0 * double(i);
        drawScene(ed, again);
        ASSERT_EQ(ed.document().strokes.size(), 2u) << d.x << "," << d.y << (backwards ? " backwards" : "");
        EXPECT_EQ(ed.document().strokes[0], first);
      }
    }
  }
}

TEST(OversketchCorpus, a_stretch_drawn_along_a_corpus_stroke_corrects_it) {
  // The middle fifth of each stroke's samples, drawn again 1.5 px off: it runs along the stroke,
  // so that stretch is replaced. Strokes whose middle crosses itself (a scribble) may refuse.
  int corrected = 0, tried = 0;
  for (const std::vector<Sample>& s : corpusAt({0, 0})) {
    Editor ed;
    drawScene(ed, s);
    std::size_t a = s.size() * 2 / 5, b = s.size() * 3 / 5;
    std::vector<Sample> part = shifted(std::vector<Sample>(s.begin() + a, s.begin() + b), {1.5, 0});
    for (std::size_t i = 0; i < part.size(); ++i) part[i].time = 4.0 * double(i);
    drawScene(ed, part);
    ++tried;
    if (ed.document().strokes.size() == 1u) {
      ++corrected;
      EXPECT_EQ(ed.undoLabel(), "Oversketch");
    }
  }
  EXPECT_GE(corrected, tried - 1) << corrected << " of " << tried;
}

}  // namespace ink
