// Format 2 round trips: models (extremes with different segment counts, drawing orders and
// hidden curves; parts; custom channels), the scene and the timeline come back exactly when on
// the grid, and as onFileGrid says otherwise.
#include <cmath>

#include <gtest/gtest.h>

#include "core/io/file_quantities.hpp"
#include "core/io/project_json.hpp"
#include "io_fixtures.hpp"

namespace ink {

TEST(ModelRoundTrip, models_scene_and_timeline_come_back_exactly) {
  Document doc = test::modelDocument();
  std::string text = saveProject(doc);
  LoadResult back = loadProject(text);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), doc);
  EXPECT_EQ(saveProject(back.value()), text);
}

TEST(ModelRoundTrip, the_fixture_covers_what_it_claims) {
  Document d = test::modelDocument();
  const DocumentModel& head = d.models[0];
  ASSERT_EQ(head.extremes.size(), 3u);
  // The same curve has different segment counts in different extremes, and the orders differ.
  EXPECT_NE(head.extremes[0].curves[0].path.segmentCount(), head.extremes[1].curves[1].path.segmentCount());
  EXPECT_NE(head.extremes[0].curves[0].id, head.extremes[1].curves[0].id);
  int hidden = 0;
  for (const Extreme& e : head.extremes)
    for (const Stroke& s : e.curves) hidden += !s.visible;
  EXPECT_EQ(hidden, 2);
  EXPECT_EQ(head.channels.size(), 4u);
  EXPECT_FALSE(head.parts.empty());
  bool kinds[4] = {};
  bool tcb = false;
  for (const Track& t : d.timeline.tracks)
    for (const Key& k : t.keys) {
      kinds[int(k.interpolation)] = true;
      tcb |= k.tension != 0 && k.continuity != 0 && k.bias != 0;
    }
  EXPECT_TRUE(kinds[0] && kinds[1] && kinds[2] && kinds[3] && tcb);
  EXPECT_NE(d.scene.camera, Camera{});
}

TEST(ModelRoundTrip, hidden_is_written_only_for_hidden_strokes) {
  Document doc = test::modelDocument();
  std::string text = saveProject(doc);
  std::size_t count = 0;
  for (std::size_t at = text.find("\"visible\""); at != std::string::npos; at = text.find("\"visible\"", at + 1)) {
    EXPECT_EQ(text.substr(at, 15), "\"visible\":false");
    ++count;
  }
  EXPECT_EQ(count, 2u);
}

TEST(ModelRoundTrip, full_precision_values_come_back_on_the_file_grid) {
  Document doc = test::modelDocument();
  DocumentModel& head = doc.models[0];
  head.channels[2].defaultValue = 0.123456789;
  head.extremes[1].coords[0] = 90.000049;
  head.extremes[1].curves[0].path.points[1].x = 1.0 / 3.0;
  doc.scene.instances[0].position.z = 2.0 / 3.0;
  doc.scene.camera.zoom = 1.23456789;
  doc.timeline.tracks[0].keys[1].value = M_PI;
  doc.timeline.tracks[0].keys[3].tension = 0.333333;
  Document expected = io::onFileGrid(doc);
  ASSERT_NE(expected, doc);
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value(), expected);
  EXPECT_EQ(back.value().models[0].channels[2].defaultValue, 0.1235);
  EXPECT_EQ(back.value().timeline.tracks[0].keys[1].value, 3.1416);
}

TEST(ModelRoundTrip, keys_out_of_order_are_saved_in_frame_order_one_per_frame) {
  Document doc = test::modelDocument();
  auto& keys = doc.timeline.tracks[2].keys;  // camera zoom, frames 0 and 100
  keys.push_back({50, 2, KeyInterpolation::Linear});
  keys.push_back({50.0001, 3, KeyInterpolation::Hold});  // the same frame on the file's grid
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  const auto& saved = back.value().timeline.tracks[2].keys;
  ASSERT_EQ(saved.size(), 3u);
  EXPECT_EQ(saved[1].frame, 50.0);
  EXPECT_EQ(saved[1].value, 3.0) << "of keys landing on one frame, the later one wins";
  EXPECT_EQ(back.value(), io::onFileGrid(doc));
}

TEST(ModelRoundTrip, out_of_range_values_are_clamped_on_save_so_the_file_still_opens) {
  Document doc = test::modelDocument();
  doc.scene.camera.zoom = 0;
  doc.scene.instances[0].orientation.yaw = NAN;
  doc.timeline.fps = 60;
  doc.timeline.frameCount = 0;
  doc.timeline.tracks[0].keys[3].bias = 4;
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().scene.camera.zoom, 0.01);
  EXPECT_EQ(back.value().scene.instances[0].orientation.yaw, 0.0);
  EXPECT_EQ(back.value().timeline.fps, 24);
  EXPECT_EQ(back.value().timeline.frameCount, 1);
  EXPECT_EQ(back.value().timeline.tracks[0].keys[3].bias, 1.0);
  EXPECT_EQ(back.value(), io::onFileGrid(doc));
}

TEST(ModelRoundTrip, next_id_is_raised_past_every_kind_of_id) {
  Document doc = test::modelDocument();
  doc.nextId = 1;
  doc.models[1].extremes[0].id = "e40";
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().nextId, 41u);
}

TEST(ModelRoundTrip, a_model_without_extremes_round_trips) {
  Document doc;
  doc.models.push_back(makeDocumentModel("m1", "empty"));
  LoadResult back = loadProject(saveProject(doc));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back.value().models, doc.models);
}

}  // namespace ink
