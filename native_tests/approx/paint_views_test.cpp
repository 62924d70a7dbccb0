// Paint per extreme and per frame (Listing 5.1, bottom; the coherence test): each
// particle placed and faded in every extreme by its own surface normal, then in-betweened in 2D
// like a control point, so nothing jumps and nothing pops.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/approx/paint_particles.hpp"
#include "core/approx/paint_views.hpp"
#include "core/model/inbetween.hpp"
#include "native_tests/approx/paint_fixtures.hpp"

namespace ink {
namespace paint_views_t {

using namespace paint_test;

// A ball of radius 50 at the origin and a model with one extreme per yaw in `yaws`, each
// posing the model turned by that yaw about the ball's centre.
struct Ball {
  ApproxSpec spec;
  std::vector<ApproxMesh> meshes;
  Model model = makeModel("m", "m");
  explicit Ball(const std::vector<double>& yaws, bool posed = true) {
    spec.objects = {ellipseObject("ball", {0, 0}, 50, 50)};
    Result<ApproxMesh> mesh = buildApproxObject(spec.objects[0]);
    EXPECT_TRUE(mesh.ok()) << mesh.error();
    meshes.push_back(mesh.valueOr(ApproxMesh{}));
    for (std::size_t e = 0; e < yaws.size(); ++e) {
      Extreme x;
      x.id = "e" + std::to_string(e);
      x.coords = {yaws[e], 0};
      model.extremes.push_back(x);
      if (posed) spec.poses.push_back(poseOf(x.id, turnedBy(yaws[e])));
    }
  }
  std::vector<PosedObject> posedIn(std::size_t e) const {
    const ApproxPose* pose = spec.poseOf(model.extremes[e].id);
    return {PosedObject{&meshes[0], pose ? objectToView(*pose, 0, meshes[0].centre, spec.pivot) : restToView()}};
  }
  PaintViews views() const {
    PaintViews v;
    v.build(model, spec, meshes);
    return v;
  }
};

SurfaceParticle particle(glm::vec3 position, glm::vec3 normal, float opacity = 1) {
  SurfaceParticle p;
  p.position = position;
  p.normal = glm::normalize(normal);
  p.radius = 2;
  p.opacity = opacity;
  return p;
}

PaintStroke strokeOf(std::string id, std::vector<SurfaceParticle> particles, BrushKind kind = BrushKind::Air) {
  PaintStroke s;
  s.id = std::move(id);
  s.style.brush.kind = kind;
  s.particles = std::move(particles);
  return s;
}

Blend onExtreme(std::size_t e) { return Blend{{{e, 1.0}}, e}; }

std::vector<PaintDab> dabsOf(const PaintViews& v, std::size_t i, const Blend& b, const DrawingTransform& t = {}) {
  Stroke out;
  v.evaluate(i, b, t, out);
  return out.paintDabs;
}

// Opacity of stroke i's single dab (0 when left out).
float opacityOf(const PaintViews& v, std::size_t i, const Blend& b) {
  const std::vector<PaintDab> d = dabsOf(v, i, b);
  return d.empty() ? 0.0f : d[0].opacity;
}

TEST(PaintViews, a_particle_facing_away_is_invisible_per_particle_and_fades_through_the_band) {
  Ball ball({0, 180});
  ball.spec.paint = {strokeOf("front", {particle({0, 0, -50}, {0, 0, -1})}),
                     strokeOf("back", {particle({0, 0, 50}, {0, 0, 1})}),
                     strokeOf("edge-on", {particle({50, 0, 0}, {1, 0, 0})}),
                     strokeOf("in the band", {particle({50, 0, 0}, {std::sqrt(1 - 0.125f * 0.125f), 0, -0.125f})})};
  const PaintViews v = ball.views();
  EXPECT_EQ(v.strokeCount(), 4u);
  EXPECT_EQ(v.particleCount(), 4u);
  EXPECT_FLOAT_EQ(opacityOf(v, 0, onExtreme(0)), 1);
  EXPECT_FLOAT_EQ(opacityOf(v, 1, onExtreme(0)), 0);
  EXPECT_FLOAT_EQ(opacityOf(v, 2, onExtreme(0)), 0);
  EXPECT_NEAR(opacityOf(v, 3, onExtreme(0)), 0.5, 1e-5) << "half way through kFadeBand";
  // The sphere turned 180 degrees: the far side faces the viewer, the near side is hidden.
  EXPECT_FLOAT_EQ(opacityOf(v, 0, onExtreme(1)), 0);
  EXPECT_FLOAT_EQ(opacityOf(v, 1, onExtreme(1)), 1);
  const std::vector<PaintDab> back = dabsOf(v, 1, onExtreme(1));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].x, 0, 1e-4);
  EXPECT_NEAR(back[0].y, 0, 1e-4);
}

// The test: a sweep between extremes in 1-degree steps. Particles painted in the first
// extreme over the whole front of a ball, the model turned by 0, 45 and 90 degrees in three
// extremes; each particle a stroke of its own, so each is followed through the sweep.
TEST(PaintViews, a_one_degree_sweep_moves_every_particle_smoothly_and_fades_instead_of_popping) {
  Ball ball({0, 45, 90});
  std::vector<PaintDab> dabs;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j)
      if (i * i + j * j <= 16) dabs.push_back({float(11.5 * i), float(11.5 * j), 3, 1, 0});
  const auto particles = particlesFromDabs(dabs, ball.posedIn(0));
  ASSERT_TRUE(particles.ok()) << particles.error();
  ASSERT_EQ(particles.value().size(), dabs.size());
  for (std::size_t k = 0; k < dabs.size(); ++k)
    ball.spec.paint.push_back(strokeOf("p" + std::to_string(k), {particles.value()[k]}));
  const PaintViews v = ball.views();

  const std::size_t n = dabs.size();
  std::vector<std::vector<PaintDab>> track(n);  // per particle, per degree (opacity 0: not drawn)
  for (int yaw = 0; yaw <= 90; ++yaw) {
    const Blend b = surroundingExtremes(ball.model, {double(yaw), 0});
    for (std::size_t k = 0; k < n; ++k) {
      const std::vector<PaintDab> d = dabsOf(v, k, b);
      ASSERT_LE(d.size(), 1u);
      track[k].push_back(d.empty() ? PaintDab{} : d[0]);
    }
  }
  std::size_t fadedOut = 0, fadedIn = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0, most = 0, steps = 0, alphaStep = 0;
    bool between = false;
    for (std::size_t f = 1; f < track[k].size(); ++f) {
      const PaintDab &a = track[k][f - 1], &b = track[k][f];
      alphaStep = std::max(alphaStep, double(std::abs(b.opacity - a.opacity)));
      between = between || (b.opacity > 0.02f && b.opacity < 0.98f);
      if (!(a.opacity > 0) || !(b.opacity > 0)) continue;  // where it is drawn in both
      const double step = std::hypot(b.x - a.x, b.y - a.y);
      sum += step, most = std::max(most, step), ++steps;
    }
    if (steps > 0 && sum > 0) EXPECT_LE(most, 3 * sum / steps + 1e-4) << "particle " << k << " jumps";
    EXPECT_LE(alphaStep, 0.05) << "particle " << k << " pops";
    const float first = track[k].front().opacity, last = track[k].back().opacity;
    if (first > 0.99f && last == 0) fadedOut += between ? 1 : 0;
    if (first == 0 && last > 0.99f) ++fadedIn;
  }
  EXPECT_GT(fadedOut, 0u) << "some paint turns away with the ball, fading through in-between values";
  EXPECT_EQ(fadedIn, 0u) << "painted on the front: nothing appears";
}

TEST(PaintViews, the_frame_places_the_dabs_as_it_places_the_curves) {
  Ball ball({0});
  ball.spec.paint = {strokeOf("p", {particle({10, 20, -std::sqrt(2500.0f - 500)}, {0.2f, 0.4f, -0.894f})})};
  ball.spec.paint[0].particles[0].angle = 0.3f;
  const PaintViews v = ball.views();
  const std::vector<PaintDab> at = dabsOf(v, 0, onExtreme(0));
  ASSERT_EQ(at.size(), 1u);
  DrawingTransform place;
  place.origin = {100, 50};
  place.c = 0, place.s = 1;  // a quarter turn
  place.widthScale = 2;
  place.identity = false;
  const std::vector<PaintDab> placed = dabsOf(v, 0, onExtreme(0), place);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_NEAR(placed[0].x, 100 - 20, 1e-3);
  EXPECT_NEAR(placed[0].y, 50 + 10, 1e-3);
  EXPECT_NEAR(placed[0].radius, 2 * at[0].radius, 1e-5);
  EXPECT_NEAR(placed[0].angle, 0.3 + M_PI / 2, 1e-5);
  EXPECT_EQ(placed[0].opacity, at[0].opacity);
}

TEST(PaintViews, a_swept_brush_keeps_the_faded_dabs_beside_shown_ones_so_the_sweep_fades) {
  Ball ball({0});
  const SurfaceParticle front = particle({0, 0, -50}, {0, 0, -1}), back = particle({0, 0, 50}, {0, 0, 1});
  ball.spec.paint = {strokeOf("round", {front, back, back, back, front}, BrushKind::Paint),
                     strokeOf("air", {front, back, back, back, front}, BrushKind::Air)};
  const PaintViews v = ball.views();
  const std::vector<PaintDab> swept = dabsOf(v, 0, onExtreme(0));
  ASSERT_EQ(swept.size(), 4u) << "the hidden run's two ends kept, its middle left out";
  EXPECT_EQ(swept[0].opacity, 1.0f);
  EXPECT_EQ(swept[1].opacity, 0.0f);
  EXPECT_EQ(swept[2].opacity, 0.0f);
  EXPECT_EQ(swept[3].opacity, 1.0f);
  EXPECT_EQ(dabsOf(v, 1, onExtreme(0)).size(), 2u) << "stamped dabs of no opacity are left out";
}

TEST(PaintViews, the_frames_stroke_carries_the_paints_id_and_brush_and_reuses_its_memory) {
  Ball ball({0});
  ball.spec.paint = {strokeOf("beard", {particle({0, 0, -50}, {0, 0, -1}), particle({5, 0, -49.7f}, {0.1f, 0, -1})},
                              BrushKind::Solid)};
  ball.spec.paint[0].primitive = "chin";
  ball.spec.paint[0].style.color = {0.3f, 0.2f, 0.1f, 1};
  const PaintViews v = ball.views();
  EXPECT_EQ(v.primitive(0), "chin");
  Stroke out;
  out.path.points = {{1, 1}};  // what the slot held before: a curve of another frame
  out.closed = true;
  v.evaluate(0, onExtreme(0), {}, out);
  EXPECT_EQ(out.id, "beard");
  EXPECT_EQ(out.style.brush.kind, BrushKind::Paint) << "Solid paints as Paint";
  EXPECT_EQ(out.style.color, ball.spec.paint[0].style.color);
  EXPECT_TRUE(out.path.points.empty());
  EXPECT_FALSE(out.closed);
  EXPECT_TRUE(out.visible);
  ASSERT_EQ(out.paintDabs.size(), 2u);
  const PaintDab* memory = out.paintDabs.data();
  v.evaluate(0, Blend{{{0, 0.5}, {0, 0.5}}, 0}, {}, out);
  EXPECT_EQ(out.paintDabs.data(), memory) << "no allocation once warm";
}

TEST(PaintViews, an_extreme_without_a_pose_shows_the_objects_at_rest_and_a_missing_mesh_shows_nothing) {
  Ball ball({0, 90}, false);
  ball.spec.paint = {strokeOf("p", {particle({10, -5, -std::sqrt(2500.0f - 125)}, {0.2f, -0.1f, -0.97f})})};
  const PaintViews v = ball.views();
  for (std::size_t e : {0u, 1u}) {
    const std::vector<PaintDab> d = dabsOf(v, 0, onExtreme(e));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_NEAR(d[0].x, 10, 1e-4);
    EXPECT_NEAR(d[0].y, -5, 1e-4);
  }
  ball.meshes[0] = ApproxMesh{};  // the object could not be built
  EXPECT_TRUE(dabsOf(ball.views(), 0, onExtreme(0)).empty());
  ball.spec.paint[0].particles[0].object = 7;  // an object that is not there
  EXPECT_TRUE(dabsOf(ball.views(), 0, onExtreme(0)).empty());
}

}  // namespace paint_views_t
}  // namespace ink
