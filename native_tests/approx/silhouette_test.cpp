// Silhouettes (dissertation 5.3.1-5.3.2; docs/approximate-3d.md, "Silhouettes"): the outline of
// a posed ellipsoid against the analytic outline of its projection, parts hidden by objects in
// front removed, runs ranked by length, and a run fitted as a curve.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "core/approx/contour.hpp"
#include "core/approx/silhouette.hpp"
#include "native_tests/approx/approx_fixtures.hpp"

namespace ink {
namespace {

using namespace approx_test;

// The largest distance (radially) of the run's points from the outline of the ellipsoid with
// semi-axes a, b, c about `centre` at rest, seen through `place`: the projection of the
// quadric x^T A x = 1 along z is the ellipse of A's Schur complement on (x, y).
double offOutline(const SilhouetteRun& run, const ObjectToView& place, glm::dvec3 centre, double a, double b, double c) {
  const glm::dmat3 q(glm::dvec3(1 / (a * a), 0, 0), glm::dvec3(0, 1 / (b * b), 0), glm::dvec3(0, 0, 1 / (c * c)));
  const glm::dmat3 inv = glm::inverse(place.linear);
  const glm::dmat3 A = glm::transpose(inv) * q * inv;  // glm: A[col][row]
  const double s00 = A[0][0] - A[2][0] * A[2][0] / A[2][2], s11 = A[1][1] - A[2][1] * A[2][1] / A[2][2];
  const double s01 = A[1][0] - A[2][0] * A[2][1] / A[2][2];
  const glm::dvec3 x0 = place.point(centre);
  double worst = 0;
  for (const glm::dvec2& p : run.points) {
    const glm::dvec2 d = p - glm::dvec2(x0);
    const double r = std::sqrt(s00 * d.x * d.x + 2 * s01 * d.x * d.y + s11 * d.y * d.y);
    worst = std::max(worst, glm::length(d) * std::abs(1 - 1 / r));
  }
  return worst;
}

double lengthOf(const SilhouetteRun& r) {
  double l = 0;
  for (std::size_t i = 1; i < r.points.size(); ++i) l += glm::length(r.points[i] - r.points[i - 1]);
  return r.closed ? l + glm::length(r.points.front() - r.points.back()) : l;
}

ApproxMesh outlineEllipsoid(Vec2 centre, double a, double b, double depth) {
  return buildApproxObject(objectOf(closedStroke(ellipsePoints(centre, a, b, 0, 160)), ApproxShape::Ellipsoid, depth))
      .value();
}

TEST(Silhouettes, a_turned_ellipsoids_outline_is_the_analytic_ellipse_of_its_projection) {
  // Semi-axes 100, 60 and (depth 0.5) 30: every turn shows a different outline.
  const ApproxMesh m = outlineEllipsoid({0, 0}, 100, 60, 0.5);
  const glm::dvec3 yawPitchRoll[] = {{0, 0, 0}, {30, 0, 0}, {0, 40, 0}, {0, 0, 25}, {35, -50, 20}, {120, 70, -40}, {90, 0, 0}};
  for (const glm::dvec3& r : yawPitchRoll) {
    const ObjectToView place = objectToView(turned(r.x, r.y, r.z), 0, glm::dvec3(m.centre), {0, 0, 0});
    const auto runs = silhouettes({{&m, place}});
    ASSERT_EQ(runs.size(), 1u) << r.x << " " << r.y << " " << r.z;
    EXPECT_TRUE(runs[0].closed);
    EXPECT_EQ(runs[0].rank, 0u);
    EXPECT_GT(runs[0].points.size(), 30u);
    EXPECT_LT(offOutline(runs[0], place, {0, 0, 0}, 100, 60, 30), 0.01 * 100) << r.x << " " << r.y << " " << r.z;
  }
}

TEST(Silhouettes, an_inflated_circle_looks_round_from_every_side) {
  const ApproxMesh m =
      buildApproxObject(objectOf(closedStroke(ellipsePoints({0, 0}, 100, 100, 0, 200)), ApproxShape::Inflated)).value();
  for (double yaw : {0.0, 25.0, 60.0, 90.0}) {
    const auto runs = silhouettes({{&m, objectToView(turned(yaw, 20, 0), 0, glm::dvec3(m.centre), {0, 0, 0})}});
    ASSERT_EQ(runs.size(), 1u) << yaw;
    EXPECT_TRUE(runs[0].closed);
    for (const glm::dvec2& p : runs[0].points) EXPECT_NEAR(glm::length(p), 100, 2.5) << yaw;
  }
}

TEST(Silhouettes, the_whole_models_turn_and_scale_show_in_the_outline) {
  const ApproxMesh m = outlineEllipsoid({200, 100}, 80, 80, 1);
  ApproxPose pose = turned(0, 0, 0);
  pose.model.rotate = {40, 20, 0};
  pose.model.scale = {1.5, 1, 1};
  pose.model.translate = {30, -10, 0};
  const ObjectToView place = objectToView(pose, 0, glm::dvec3(m.centre), {0, 0, 0});
  const auto runs = silhouettes({{&m, place}});
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_LT(offOutline(runs[0], place, {200, 100, 0}, 80, 80, 80), 0.01 * 120);
}

TEST(Silhouettes, a_small_sphere_in_front_cuts_the_big_ones_outline_and_behind_is_hidden) {
  const ApproxMesh big = outlineEllipsoid({0, 0}, 100, 100, 1), small = outlineEllipsoid({0, 0}, 20, 20, 1);
  ApproxPose front;
  front.objects.resize(2);
  front.objects[1].translate = {100, 0, -150};  // over the big one's right edge, nearer the viewer
  std::vector<PosedObject> objects{{&big, objectToView(front, 0, glm::dvec3(big.centre), {0, 0, 0})},
                                   {&small, objectToView(front, 1, glm::dvec3(small.centre), {0, 0, 0})}};
  auto runs = silhouettes(objects);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].object, 0u);
  EXPECT_FALSE(runs[0].closed);
  // The small disc (radius 20 about (100, 0)) covers the big circle's arc within about 2 x
  // asin(20 / 200) x 2 of angle: some 40 px of its 628.
  const double full = 2 * M_PI * 100, cut = lengthOf(runs[0]);
  EXPECT_LT(cut, full - 30);
  EXPECT_GT(cut, full - 50);
  for (const glm::dvec2& p : runs[0].points) EXPECT_GT(glm::length(p - glm::dvec2(100, 0)), 20 - 0.5);
  EXPECT_EQ(runs[1].object, 1u);
  EXPECT_TRUE(runs[1].closed);
  EXPECT_NEAR(lengthOf(runs[1]), 2 * M_PI * 20, 0.02 * 2 * M_PI * 20);

  ApproxPose behind;
  behind.objects.resize(2);
  behind.objects[1].translate = {0, 0, 150};
  objects[0].place = objectToView(behind, 0, glm::dvec3(big.centre), {0, 0, 0});
  objects[1].place = objectToView(behind, 1, glm::dvec3(small.centre), {0, 0, 0});
  runs = silhouettes(objects);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].object, 0u);
  EXPECT_TRUE(runs[0].closed);
}

TEST(Silhouettes, an_object_cut_twice_gives_runs_ranked_by_length) {
  const ApproxMesh big = outlineEllipsoid({0, 0}, 100, 100, 1), small = outlineEllipsoid({0, 0}, 20, 20, 1);
  ApproxPose pose;
  pose.objects.resize(3);
  pose.objects[1].translate = {100, 0, -150};
  pose.objects[2].translate = {0, 100, -150};  // a quarter turn further: a short arc between
  std::vector<PosedObject> objects;
  objects.push_back({&big, objectToView(pose, 0, glm::dvec3(big.centre), {0, 0, 0})});
  for (std::size_t i = 1; i < 3; ++i) objects.push_back({&small, objectToView(pose, i, glm::dvec3(small.centre), {0, 0, 0})});
  const auto runs = silhouettes(objects);
  std::vector<SilhouetteRun> mine;
  for (const auto& r : runs)
    if (r.object == 0) mine.push_back(r);
  ASSERT_EQ(mine.size(), 2u);
  EXPECT_EQ(mine[0].rank, 0u);
  EXPECT_EQ(mine[1].rank, 1u);
  EXPECT_GT(lengthOf(mine[0]), 2.5 * lengthOf(mine[1]));  // three quarters against one
  // A minimum length drops the short run.
  std::size_t bigRuns = 0;
  for (const auto& r : silhouettes(objects, 200)) bigRuns += r.object == 0;
  EXPECT_EQ(bigRuns, 1u);
}

TEST(Silhouettes, an_inflated_form_turned_shows_its_own_fold_hidden) {
  // The peanut yawed 70 degrees: the near lobe covers part of the far one's outline.
  const ApproxMesh m = buildApproxObject(objectOf(closedStroke(peanutPoints(100, 102)), ApproxShape::Inflated)).value();
  const auto atRest = silhouettes({{&m, restToView()}});
  ASSERT_EQ(atRest.size(), 1u);
  EXPECT_TRUE(atRest[0].closed);
  const ObjectToView place = objectToView(turned(70, 0, 0), 0, glm::dvec3(m.centre), {0, 0, 0});
  double contour = 0;
  for (const ContourLoop& loop : contourLoops(m, place))
    for (std::size_t i = 0; i < loop.points.size(); ++i)
      contour += glm::length(glm::dvec2(loop.points[(i + 1) % loop.points.size()].view - loop.points[i].view));
  const auto runs = silhouettes({{&m, place}});
  ASSERT_GE(runs.size(), 1u);
  double seen = 0;
  for (const auto& r : runs) seen += lengthOf(r);
  EXPECT_FALSE(runs[0].closed && runs.size() == 1);
  EXPECT_LT(seen, 0.95 * contour);  // the fold behind the near lobe is gone
  EXPECT_GT(seen, 0.5 * contour);   // and the rest is kept
}

TEST(Silhouettes, objects_that_cannot_be_shown_are_left_out_and_the_rest_still_drawn) {
  const ApproxMesh m = outlineEllipsoid({0, 0}, 50, 40, 1);
  ApproxPose flat = turned(0, 0, 0);
  flat.objects[0].scale = {0, 1, 1};  // no inverse: nothing to see
  ApproxPose nan = turned(std::nan(""), 0, 0);
  const ApproxMesh empty;
  const std::vector<PosedObject> objects{{&m, objectToView(flat, 0, glm::dvec3(m.centre), {0, 0, 0})},
                                         {&m, objectToView(nan, 0, glm::dvec3(m.centre), {0, 0, 0})},
                                         {nullptr, restToView()},
                                         {&empty, restToView()},
                                         {&m, restToView()}};
  const auto runs = silhouettes(objects);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].object, 4u);
  EXPECT_TRUE(silhouettes({}).empty());
  auto hit = castRay(objects, {0, 0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->object, 4u);
  auto rim = nearestRim(objects, {80, 0});
  ASSERT_TRUE(rim);
  EXPECT_EQ(rim->object, 4u);
}

TEST(FitSilhouette, the_fitted_curve_stays_within_tolerance_of_the_run) {
  const ApproxMesh m = outlineEllipsoid({0, 0}, 100, 60, 1);
  const auto runs = silhouettes({{&m, objectToView(turned(25, 15, 0), 0, glm::dvec3(m.centre), {0, 0, 0})}});
  ASSERT_EQ(runs.size(), 1u);
  const StrokePath path = fitSilhouette(runs[0], 0.5, 2.0f);
  ASSERT_GT(path.segmentCount(), 0u);
  EXPECT_LT(path.segmentCount(), runs[0].points.size() / 3);  // curves, not the polyline again
  EXPECT_EQ(path.points.front(), path.points.back());         // closed
  for (float w : path.widths) EXPECT_FLOAT_EQ(w, 2.0f);
  for (const glm::dvec2& p : runs[0].points) {
    double nearest = INFINITY;
    for (std::size_t s = 0; s < path.segmentCount(); ++s) nearest = std::min(nearest, glm::length(path.segment(s).at(path.segment(s).nearestT(p)) - p));
    EXPECT_LT(nearest, 0.5 + 0.05);
  }
}

}  // namespace
}  // namespace ink
