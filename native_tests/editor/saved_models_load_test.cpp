// Whatever the editor accepts into a model, the file keeps: documents built only through
// Editor operations load back (loadProject(saveProject(d)).ok()), near the file's decimal grid
// included, and the operations refuse, as values, what the reader would refuse.
#include <gtest/gtest.h>

#include "core/editor/editor.hpp"
#include "core/io/project_json.hpp"
#include "native_tests/editor/pointer_script.hpp"

namespace ink {

using namespace ink::test;

namespace {
// The model's id after making one from a drawn line.
std::string modelWithALine(Editor& ed) {
  draw(ed, line({100, 100}, {500, 100}));
  ed.select({ed.document().strokes.at(0).id});
  return ed.createModel("walker", true).value();
}

void expectLoadsBack(const Editor& ed) {
  LoadResult back = loadProject(saveProject(ed.document()));
  ASSERT_TRUE(back.ok()) << back.error();
  // Edits put channel values on the grid already: the file gives back exactly these.
  const auto& models = ed.document().models;
  ASSERT_EQ(back.value().models.size(), models.size());
  for (std::size_t i = 0; i < models.size(); ++i) {
    EXPECT_EQ(back.value().models[i].channels, models[i].channels);
    ASSERT_EQ(back.value().models[i].extremes.size(), models[i].extremes.size());
    for (std::size_t k = 0; k < models[i].extremes.size(); ++k)
      EXPECT_EQ(back.value().models[i].extremes[k].coords, models[i].extremes[k].coords);
  }
}
}  // namespace

TEST(SavedModels, extremes_closer_than_the_file_grid_are_one_place) {
  Editor ed;
  std::string m = modelWithALine(ed);
  ASSERT_TRUE(ed.createExtreme(m, {45, 10}).ok());
  auto r = ed.createExtreme(m, {45.00004, 10});
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.error().empty());
  ASSERT_TRUE(ed.createExtreme(m, {45.0001, 10}).ok()) << "one grid step apart is a different place";
  EXPECT_EQ(ed.document().models.at(0).extremes.size(), 3u);
  expectLoadsBack(ed);
}

TEST(SavedModels, yaw_that_rounds_to_a_full_turn_is_yaw_zero) {
  Editor ed;
  std::string m = modelWithALine(ed);  // first extreme at yaw 0, pitch 0
  Document before = ed.document();
  EXPECT_FALSE(ed.createExtreme(m, {359.99996, 0}).ok());
  EXPECT_EQ(ed.document(), before);
  auto r = ed.createExtreme(m, {359.99996, 5});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(ed.document().models.at(0).extremes.back().coords, (std::vector<double>{0, 5}));
  EXPECT_FALSE(ed.moveExtreme(m, r.value(), {-0.00001, 0}).ok()) << "snaps to yaw 0, pitch 0: taken";
  expectLoadsBack(ed);
}

TEST(SavedModels, moved_extremes_land_on_the_grid) {
  Editor ed;
  std::string m = modelWithALine(ed);
  auto r = ed.createExtreme(m, {90, 0});
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(ed.moveExtreme(m, r.value(), {123.456789, -12.345678}).ok());
  EXPECT_EQ(ed.document().models.at(0).extremes.back().coords, (std::vector<double>{123.4568, -12.3457}));
  expectLoadsBack(ed);
}

TEST(SavedModels, channel_ranges_narrower_than_the_grid_are_refused) {
  Editor ed;
  std::string m = modelWithALine(ed);
  Document before = ed.document();
  for (auto [lo, hi] : {std::pair{0.0, 0.00004}, std::pair{1.0, 1.00004}, std::pair{2.00001, 2.00004}}) {
    auto r = ed.addChannel(m, "twitch", lo, hi, lo);
    EXPECT_FALSE(r.ok()) << lo << ".." << hi;
    EXPECT_FALSE(r.error().empty());
    EXPECT_EQ(ed.document(), before);
  }
  EXPECT_FALSE(ed.addChannel(m, "huge", -2e6, 1, 0).ok()) << "the file holds channel values within 1e6";
  auto ok = ed.addChannel(m, "blink", 0, 0.0001, 0.00004);
  ASSERT_TRUE(ok.ok()) << ok.error();
  const Channel& c = ed.document().models.at(0).channels.back();
  EXPECT_EQ(c.max, 0.0001);
  EXPECT_EQ(c.defaultValue, 0.0) << "the default snaps too";
  expectLoadsBack(ed);
}

TEST(SavedModels, a_default_just_outside_the_range_snaps_into_it_or_is_refused) {
  Editor ed;
  std::string m = modelWithALine(ed);
  EXPECT_TRUE(ed.addChannel(m, "smile", -1, 1, 1.00004).ok()) << "1.00004 is 1 on the grid";
  EXPECT_FALSE(ed.addChannel(m, "frown", -1, 1, 1.0002).ok());
  expectLoadsBack(ed);
}

TEST(SavedModels, many_edits_near_the_grid_always_load_back) {
  Editor ed;
  std::string m = modelWithALine(ed);
  ASSERT_TRUE(ed.addChannel(m, "smile", -1.00003, 0.99996, 0.33333).ok());
  // Steps of 0.00003 on yaw, crossing the 360 seam, and on the custom channel: some land on
  // taken grid places and are refused; what is accepted must load back.
  int accepted = 0, refused = 0;
  for (int i = 0; i < 40; ++i) {
    double yaw = 359.9995 + 0.00003 * i;
    double smile = 0.33333 + 0.00003 * (i % 7);
    auto r = ed.createExtreme(m, {yaw, 0, smile});
    (r.ok() ? accepted : refused)++;
    if (r.ok() && i % 3 == 0) ed.moveExtreme(m, r.value(), {yaw + 0.00002, 0.00004, smile});
  }
  EXPECT_GT(accepted, 0);
  EXPECT_GT(refused, 0);
  expectLoadsBack(ed);
}

}  // namespace ink
