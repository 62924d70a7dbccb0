#include "core/deform/two_stroke.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/deform/arc_pieces.hpp"

namespace ink {

namespace {

std::vector<Vec2> line(Vec2 a, Vec2 b, int samples) {
  std::vector<Vec2> out;
  for (int k = 0; k < samples; ++k) out.push_back(a + (b - a) * (double(k) / (samples - 1)));
  return out;
}

std::vector<Vec2> wiggle(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(-6, 6);
  std::vector<Vec2> out{{20, 20}};
  for (int k = 0; k < 60; ++k) out.push_back(out.back() + Vec2{3 + step(rng), 2 + step(rng)});
  return out;
}

Vec2 turned(Vec2 p, Vec2 about, double degrees, double scale) {
  double a = degrees * std::numbers::pi / 180;
  Vec2 w = p - about;
  return about + scale * Vec2{std::cos(a) * w.x - std::sin(a) * w.y, std::sin(a) * w.x + std::cos(a) * w.y};
}

DeformSettings globalSettings(int segments = 8) {
  DeformSettings s;
  s.local = false;
  s.segments = segments;
  return s;
}

}  // namespace

TEST(TwoStroke, identical_source_and_deformation_strokes_change_nothing) {
  FfdGrid rest = restGrid({0, 0}, {300, 200}, 12, 9);
  for (unsigned seed : {1u, 2u, 3u}) {
    std::vector<Vec2> stroke = wiggle(seed);
    for (bool local : {true, false}) {
      DeformSettings s = globalSettings(13);
      s.local = local;
      Result<FfdGrid> r = deformGrid(rest, stroke, stroke, s);
      ASSERT_TRUE(r.ok()) << r.error();
      EXPECT_EQ(r.value().points, rest.points);  // exactly: every piece's move is the identity
    }
  }
}

TEST(TwoStroke, a_turned_and_scaled_copy_of_the_source_turns_and_scales_the_whole_grid) {
  FfdGrid rest = restGrid({0, 0}, {300, 200}, 8, 8);
  std::vector<Vec2> source = line({50, 100}, {250, 120}, 30), deformation;
  for (Vec2 p : source) deformation.push_back(turned(p, {150, 100}, 35, 1.5));
  Result<FfdGrid> r = deformGrid(rest, source, deformation, globalSettings(5));
  ASSERT_TRUE(r.ok()) << r.error();
  for (std::size_t k = 0; k < rest.points.size(); ++k)
    EXPECT_NEAR(glm::distance(r.value().points[k], turned(rest.points[k], {150, 100}, 35, 1.5)), 0.0, 1e-9);
}

TEST(TwoStroke, local_deformation_leaves_grid_points_farther_than_the_reach_untouched) {
  FfdGrid rest = restGrid({0, 0}, {200, 200}, 16, 16);
  std::vector<Vec2> source = line({60, 50}, {140, 50}, 9), deformation = line({60, 80}, {140, 80}, 17);
  DeformSettings s;
  s.reach = 30;
  Result<FfdGrid> r = deformGrid(rest, source, deformation, s);
  ASSERT_TRUE(r.ok()) << r.error();
  ArcPiece whole{source, polylineLength(source)};
  int moved = 0, kept = 0;
  for (std::size_t k = 0; k < rest.points.size(); ++k) {
    if (distanceToPiece(whole, rest.points[k]) > s.reach) {
      EXPECT_EQ(r.value().points[k], rest.points[k]);
      ++kept;
    } else {
      // Source and deformation are parallel and equally long: every piece moves 30 px up.
      EXPECT_NEAR(glm::distance(r.value().points[k], rest.points[k] + Vec2{0, 30}), 0.0, 1e-12);
      ++moved;
    }
  }
  EXPECT_GT(moved, 20);
  EXPECT_GT(kept, 200);

  s.local = false;  // a global deformation moves them all
  Result<FfdGrid> all = deformGrid(rest, source, deformation, s);
  for (std::size_t k = 0; k < rest.points.size(); ++k)
    EXPECT_NEAR(glm::distance(all.value().points[k], rest.points[k] + Vec2{0, 30}), 0.0, 1e-12);
}

TEST(TwoStroke, each_grid_point_follows_its_nearest_source_piece) {
  // Two pieces of 100 px: the deformation keeps the left one and turns the right one 30 degrees
  // up about the joint (100, 0).
  FfdGrid rest = restGrid({0, -50}, {200, 50}, 4, 2);
  std::vector<Vec2> source{{0, 0}, {100, 0}, {200, 0}};
  std::vector<Vec2> deformation{{0, 0}, {100, 0}, turned({200, 0}, {100, 0}, 30, 1)};
  Result<FfdGrid> r = deformGrid(rest, source, deformation, globalSettings(2));
  ASSERT_TRUE(r.ok()) << r.error();
  for (int j = 0; j <= 2; ++j) {
    for (int i : {0, 1})  // x = 0 and 50: nearest the left piece, which stays
      EXPECT_NEAR(glm::distance(r.value().at(i, j), rest.at(i, j)), 0.0, 1e-9);
    for (int i : {3, 4})  // x = 150 and 200: nearest the right piece, turned with it
      EXPECT_NEAR(glm::distance(r.value().at(i, j), turned(rest.at(i, j), {100, 0}, 30, 1)), 0.0, 1e-9);
  }
}

TEST(TwoStroke, a_straight_source_and_an_arc_bend_a_lamppost_into_that_arc) {
  // The lamppost: 41 control points up x = 0. The deformation stroke: a quarter-ish arc of
  // radius R about (R, 0), as long as the lamppost, leaving the base upright and curving right.
  const double height = 200, R = 200, sweep = height / R;
  std::vector<Vec2> lamppost = line({0, 0}, {0, height}, 41);
  std::vector<Vec2> arc;
  for (int k = 0; k <= 64; ++k) {
    double a = sweep * k / 64;
    arc.push_back(Vec2{R, 0} + R * Vec2{-std::cos(a), std::sin(a)});
  }
  DeformSettings s;
  s.cellsX = 2, s.cellsY = 16, s.segments = 16;
  FfdGrid rest = restGrid({0, 0}, {0, height}, s.cellsX, s.cellsY);  // widened to 1 px
  Result<FfdGrid> r = deformGrid(rest, lamppost, arc, s);
  ASSERT_TRUE(r.ok()) << r.error();

  std::vector<Vec2> bent = lamppost;
  deformPoints(r.value(), bent);
  EXPECT_NEAR(glm::distance(bent.front(), arc.front()), 0.0, 1e-9);  // the base stays put
  EXPECT_NEAR(glm::distance(bent.back(), arc.back()), 0.0, 1e-9);    // the top lands on the arc's end
  // The Bernstein blend of the lattice rows pulls the curve inside its control points by at most
  // L^2 / (8 n R) (n = cellsY; t(1-t)/(2n) times the curvature term), and the lattice points sit
  // on chords of the N pieces, inside the arc by at most (L/N)^2 / (8 R): 1.66 px here.
  const double tolerance = height * height / (8 * s.cellsY * R) + std::pow(height / s.segments, 2) / (8 * R);
  double previousAngle = -1;
  for (Vec2 p : bent) {
    EXPECT_NEAR(glm::distance(p, Vec2{R, 0}), R, tolerance);
    double angle = std::atan2(p.y, R - p.x);
    EXPECT_GT(angle, previousAngle);  // in order along the arc, no folds
    previousAngle = angle;
  }
  EXPECT_GT(bent[20].x, 20);  // really bent: the middle left the vertical by the arc's sagitta
}

TEST(TwoStroke, degenerate_strokes_are_refused_saying_which) {
  FfdGrid rest = restGrid({0, 0}, {100, 100}, 4, 4);
  std::vector<Vec2> good = line({10, 10}, {90, 90}, 5);
  const double nan = std::nan("");
  const std::vector<std::vector<Vec2>> bad{{}, {{5, 5}}, {{5, 5}, {5, 5}}, {{0, 0}, {nan, 3}}, {{0, 0}, {INFINITY, 0}}};
  for (const auto& stroke : bad) {
    for (bool asSource : {true, false}) {
      Result<FfdGrid> r = asSource ? deformGrid(rest, stroke, good, {}) : deformGrid(rest, good, stroke, {});
      EXPECT_FALSE(r.ok());
      EXPECT_NE(r.error().find(asSource ? "source stroke" : "deformation stroke"), std::string::npos) << r.error();
    }
  }
}

TEST(TwoStroke, strokes_of_very_different_lengths_are_refused_beyond_the_ratio) {
  FfdGrid rest = restGrid({0, 0}, {100, 100}, 4, 4);
  std::vector<Vec2> source = line({10, 50}, {20, 50}, 3);  // 10 px
  EXPECT_TRUE(deformGrid(rest, source, line({10, 50}, {10 + 10 * kMaxStrokeLengthRatio, 50}, 3), {}).ok());
  Result<FfdGrid> longer = deformGrid(rest, source, line({10, 50}, {10 + 11 * kMaxStrokeLengthRatio, 50}, 3), {});
  EXPECT_FALSE(longer.ok());
  EXPECT_NE(longer.error().find("longer"), std::string::npos) << longer.error();
  Result<FfdGrid> shorter = deformGrid(rest, source, line({10, 50}, {10.5, 50}, 3), {});
  EXPECT_FALSE(shorter.ok());
  EXPECT_NE(shorter.error().find("shorter"), std::string::npos) << shorter.error();
}

TEST(TwoStroke, settings_out_of_range_and_malformed_grids_are_refused) {
  FfdGrid rest = restGrid({0, 0}, {100, 100}, 4, 4);
  std::vector<Vec2> a = line({10, 10}, {90, 90}, 5), b = line({10, 20}, {90, 95}, 5);
  auto with = [](auto change) {
    DeformSettings s;
    change(s);
    return s;
  };
  const std::vector<DeformSettings> bad{
      with([](DeformSettings& s) { s.cellsX = 0; }),     with([](DeformSettings& s) { s.cellsY = 33; }),
      with([](DeformSettings& s) { s.segments = 0; }),   with([](DeformSettings& s) { s.segments = 65; }),
      with([](DeformSettings& s) { s.reach = 1.5e9; }),  with([](DeformSettings& s) { s.reach = -5; }),
      with([](DeformSettings& s) { s.reach = std::nan(""); }), with([](DeformSettings& s) { s.reach = INFINITY; })};
  for (const DeformSettings& s : bad) {
    Result<FfdGrid> r = deformGrid(rest, a, b, s);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.error(), deformSettingsProblem(s));
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_EQ(deformSettingsProblem(DeformSettings{}), "");
  EXPECT_TRUE(deformGrid(rest, a, b, with([](DeformSettings& s) { s.cellsX = 32, s.segments = 64, s.reach = 0; })).ok());

  FfdGrid broken = rest;
  broken.points.pop_back();
  EXPECT_FALSE(deformGrid(broken, a, b, {}).ok());
  broken = rest;
  broken.points[3].x = std::nan("");
  Result<FfdGrid> r = deformGrid(broken, a, b, {});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().find("finite"), std::string::npos) << r.error();
}

}  // namespace ink
