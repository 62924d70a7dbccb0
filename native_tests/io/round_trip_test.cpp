// Save then load gives the document back: exactly when its numbers are on the file's grids,
// and onFileGrid(document) in general.
#include <cmath>

#include <gtest/gtest.h>

#include "core/io/file_quantities.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

TEST(ProjectRoundTrip, every_field_comes_back_exactly) {
  Document doc = test::everyFieldDocument();
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), doc);
}

TEST(ProjectRoundTrip, the_fixture_really_covers_dots_fills_devices_and_styles) {
  Document doc = test::everyFieldDocument();
  bool dot = false, filledClosed = false, mouse = false, touch = false, noSamples = false;
  for (const Stroke& s : doc.strokes) {
    dot |= s.path.points.size() == 1;
    filledClosed |= s.closed && s.style.fill.has_value();
    mouse |= s.device == Device::Mouse;
    touch |= s.device == Device::Touch;
    noSamples |= s.samples.empty();
  }
  EXPECT_TRUE(dot && filledClosed && mouse && touch && noSamples);
  EXPECT_NE(doc.strokes[0].style.pressure, PressureCurve{});
  EXPECT_NE(doc.strokes[0].fit, FitSettings{});
}

TEST(ProjectRoundTrip, full_precision_drawing_comes_back_on_the_file_grid) {
  Document doc = test::syntheticDocument(30, 200);
  Document expected = io::onFileGrid(doc);
  ASSERT_NE(expected, doc) << "synthetic positions should not already be on the grid";
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), expected);
}

TEST(ProjectRoundTrip, the_grid_moves_positions_and_times_by_at_most_half_a_step) {
  Document doc = test::syntheticDocument(10, 200);
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  double worstPosition = 0, worstTime = 0, worstPressure = 0;
  for (std::size_t k = 0; k < doc.strokes.size(); ++k) {
    const auto& a = doc.strokes[k].samples;
    const auto& b = back.value().strokes[k].samples;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      worstPosition = std::max({worstPosition, std::abs(a[i].x - b[i].x), std::abs(a[i].y - b[i].y)});
      worstTime = std::max(worstTime, std::abs(a[i].time - b[i].time));
      worstPressure = std::max(worstPressure, double(std::abs(a[i].pressure - b[i].pressure)));
    }
  }
  EXPECT_LE(worstPosition, 0.0005 + 1e-9);
  EXPECT_LE(worstTime, 0.0005 + 1e-9);
  EXPECT_LE(worstPressure, 0.00005 + 1e-7);
  EXPECT_GT(worstPosition, 0.0) << "the test needs values off the grid";
}

TEST(ProjectRoundTrip, saving_a_loaded_file_gives_the_same_text) {
  std::string first = saveProject(test::syntheticDocument(20, 50));
  LoadResult back = loadProject(first);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(saveProject(back.value()), first);
}

TEST(ProjectRoundTrip, out_of_range_values_are_clamped_on_save_so_the_file_still_opens) {
  Document doc = test::everyFieldDocument();
  Stroke& s = doc.strokes[0];
  s.path.points[0] = {1e12, NAN};
  s.path.widths[1] = -3;
  s.samples[0].pressure = 7;
  s.samples[1].time = INFINITY;
  s.style.color.r = 2;
  s.style.pressure.gamma = 0;
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  const Stroke& b = back.value().strokes[0];
  EXPECT_EQ(b.path.points[0], Vec2(1e9, 0));
  EXPECT_EQ(b.path.widths[1], 0.0f);
  EXPECT_EQ(b.samples[0].pressure, 1.0f);
  EXPECT_EQ(b.samples[1].time, 1e9);
  EXPECT_EQ(b.style.color.r, 1.0f);
  EXPECT_EQ(b.style.pressure.gamma, 0.1f);
  EXPECT_EQ(back.value(), io::onFileGrid(doc));
}

TEST(ProjectRoundTrip, malformed_utf8_in_the_name_is_replaced_not_written) {
  Document doc;
  doc.name = std::string("bad \xC3( name \xFF");
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().name, "bad \xEF\xBF\xBD( name \xEF\xBF\xBD");
}

TEST(ProjectRoundTrip, next_id_that_would_reuse_an_id_is_raised_past_it) {
  Document doc = test::everyFieldDocument();
  doc.nextId = 2;  // "s7" exists
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().nextId, 8u);
  EXPECT_FALSE(back.value().indexOf(back.value().newStrokeId()).has_value());
}

TEST(ProjectRoundTrip, an_empty_document_round_trips) {
  Document doc;
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), doc);
}

}  // namespace ink
