// The online fitter on strokes with sharp corners and pen noise (lettering, zig-zags, stars,
// hatching), at the tolerances the brush panel offers: as economical as the batch fit, every
// sample within tolerance, one segment per straight leg, no stub before a corner.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/stroke/fit/scales.hpp"
#include "core/stroke/online_fitter.hpp"
#include "native_tests/stroke/path_distance.hpp"
#include "native_tests/support/corner_strokes.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

namespace {

// The brush panel's tolerance slider runs 0.1..5 px (public/index.html), default 1.
constexpr double kUiTolerances[] = {0.1, 0.25, 0.5, 1.0, 2.0, 3.5, 5.0};

FitSettings at(double tolerance) {
  FitSettings s;
  s.tolerance = tolerance;
  return s;
}

double ratioToBatch(const std::vector<Sample>& samples, double tolerance, std::size_t& online,
                    std::size_t& batch) {
  online = test::fitOnline(samples, at(tolerance)).committedSegments();
  batch = fitBatch(samples, at(tolerance), PressureCurve{}, Device::Pen).segmentCount();
  return double(online) / double(batch);
}

// The polylines of the shapes, for pens with other noise and speeds than the fixed set.
std::vector<std::vector<Vec2>> shapes() {
  std::vector<Vec2> star;
  for (int k = 0; k <= 5; ++k) {
    double a = -3.14159265358979 / 2 + k * 4.0 * 3.14159265358979 / 5.0;
    star.push_back(Vec2{300 + 90 * std::cos(a), 300 + 90 * std::sin(a)});
  }
  std::vector<Vec2> w{{200, 200}, {225, 300}, {250, 230}, {275, 300}, {300, 200}};
  std::vector<Vec2> hatching;
  for (int k = 0; k < 9; ++k) hatching.push_back(Vec2{k % 2 ? 220.0 : 100.0, 100.0 + 7.0 * k});
  return {test::zigZag(), star, w, hatching};
}

}  // namespace

TEST(OnlineFitterCorners, within_a_quarter_of_the_batch_fit_at_every_tolerance_of_the_panel) {
  for (double tolerance : kUiTolerances) {
    for (const auto& stroke : test::cornerStrokes()) {
      std::size_t online, batch;
      double ratio = ratioToBatch(stroke.samples, tolerance, online, batch);
      std::printf("  tolerance %.2f %-14s online %3zu batch %3zu ratio %.3f\n", tolerance,
                  stroke.name.c_str(), online, batch, ratio);
      EXPECT_LE(ratio, 1.25) << stroke.name << " at tolerance " << tolerance;
    }
    for (const auto& name : test::drawnStrokeNames()) {
      std::size_t online, batch;
      double ratio = ratioToBatch(test::corpus().at(name), tolerance, online, batch);
      std::printf("  tolerance %.2f %-14s online %3zu batch %3zu ratio %.3f\n", tolerance,
                  name.c_str(), online, batch, ratio);
      EXPECT_LE(ratio, 1.25) << name << " at tolerance " << tolerance;
    }
  }
}

TEST(OnlineFitterCorners, every_sample_lies_within_tolerance) {
  for (double tolerance : kUiTolerances) {
    for (const auto& stroke : test::cornerStrokes()) {
      OnlineFitter fitter = test::fitOnline(stroke.samples, at(tolerance));
      EXPECT_LE(test::worstDistance(fitter.committed(), stroke.samples), tolerance + 1e-6)
          << stroke.name << " at tolerance " << tolerance;
    }
    for (const auto& name : test::drawnStrokeNames()) {
      const auto& samples = test::corpus().at(name);
      OnlineFitter fitter = test::fitOnline(samples, at(tolerance));
      EXPECT_LE(test::worstDistance(fitter.committed(), samples), tolerance + 1e-6)
          << name << " at tolerance " << tolerance;
    }
  }
}

TEST(OnlineFitterCorners, noisy_pens_at_other_speeds_stay_within_a_quarter_of_the_batch_fit) {
  // Four shapes, three noise levels, four pens each (seeds; how much they slow into a corner):
  // the fixed strokes above are not a lucky draw.
  for (double noise : {0.2, 0.35, 0.6}) {
    for (double tolerance : kUiTolerances) {
      for (const auto& shape : shapes()) {
        for (unsigned seed = 1; seed <= 4; ++seed) {
          test::PenMotion pen;
          pen.noise = noise;
          pen.seed = seed;
          pen.slowSpeed = 0.1 + 0.05 * (seed % 4);
          std::vector<Sample> samples = test::drawPolyline(shape, pen);
          OnlineFitter fitter = test::fitOnline(samples, at(tolerance));
          std::size_t batch =
              fitBatch(samples, at(tolerance), PressureCurve{}, Device::Pen).segmentCount();
          EXPECT_LE(double(fitter.committedSegments()), 1.25 * double(batch))
              << "noise " << noise << " tolerance " << tolerance << " seed " << seed;
          EXPECT_LE(test::worstDistance(fitter.committed(), samples), tolerance + 1e-6)
              << "noise " << noise << " tolerance " << tolerance << " seed " << seed;
        }
      }
    }
  }
}

TEST(OnlineFitterCorners, straight_legs_get_one_segment_each_and_corners_at_the_vertices) {
  for (double tolerance : kUiTolerances) {
    for (const auto& stroke : test::cornerStrokes()) {
      if (stroke.name.find("Noisy") != std::string::npos ||
          stroke.name.find("noisy") != std::string::npos)
        continue;
      OnlineFitter fitter = test::fitOnline(stroke.samples, at(tolerance));
      const StrokePath& path = fitter.committed();
      ASSERT_EQ(path.segmentCount(), std::size_t(stroke.legs))
          << stroke.name << " at tolerance " << tolerance;
      for (std::size_t j = 0; j + 1 < path.segmentCount(); ++j) {
        EXPECT_TRUE(fitter.cornerJoins()[j]) << stroke.name << " join " << j;
        // The pen passed the vertex exactly: the corner join is that sample.
        Vec2 join = path.segment(j).p[3];
        double nearest = 1e300;
        for (const Sample& s : stroke.samples)
          nearest = std::min(nearest, glm::distance(join, Vec2{s.x, s.y}));
        EXPECT_LT(nearest, 1e-9) << stroke.name;
      }
    }
  }
}

TEST(OnlineFitterCorners, no_stub_is_committed_just_before_a_corner) {
  // The fault this guards against: a 1-3 px segment between the leg and the corner, because the
  // leg's tail was committed where the tangent already saw round the corner.
  for (double tolerance : kUiTolerances) {
    double scale = fit::cornerScale(tolerance);
    for (const auto& stroke : test::cornerStrokes()) {
      bool noisy = stroke.name.find("oisy") != std::string::npos;
      // Under noise larger than the tolerance every segment is short; there is no leg to speak of.
      if (noisy && tolerance < 1.0) continue;
      OnlineFitter fitter = test::fitOnline(stroke.samples, at(tolerance));
      const StrokePath& path = fitter.committed();
      for (std::size_t j = 0; j + 1 < path.segmentCount(); ++j) {
        if (!fitter.cornerJoins()[j]) continue;
        Cubic c = path.segment(j);
        EXPECT_GE(glm::distance(c.p[0], c.p[3]), scale)
            << stroke.name << " segment " << j << " before a corner at tolerance " << tolerance;
      }
    }
  }
}

TEST(OnlineFitterCorners, committed_segments_never_change_and_frames_do_not_matter) {
  for (double tolerance : {0.5, 1.0, 5.0}) {
    for (const auto& stroke : test::cornerStrokes()) {
      OnlineFitter oneByOne(at(tolerance), PressureCurve{}, Device::Pen);
      OnlineFitter framed(at(tolerance), PressureCurve{}, Device::Pen);
      StrokePath before;
      for (std::size_t i = 0; i < stroke.samples.size(); ++i) {
        oneByOne.add(stroke.samples[i]);
        const StrokePath& now = oneByOne.committed();
        ASSERT_GE(now.points.size(), before.points.size()) << stroke.name;
        for (std::size_t k = 0; k < before.points.size(); ++k)
          ASSERT_EQ(now.points[k], before.points[k]) << stroke.name << " point " << k;
        before = now;
        framed.add(stroke.samples[i]);
        if (i % 4 == 3) {
          StrokePath shown = framed.current();
          ASSERT_LE(test::worstDistance(shown, framed.samples()), tolerance + 1e-6)
              << stroke.name << " shown after sample " << i;
        }
      }
      oneByOne.finish();
      framed.finish();
      for (std::size_t k = 0; k < before.points.size(); ++k)
        ASSERT_EQ(oneByOne.committed().points[k], before.points[k]) << stroke.name;
      EXPECT_EQ(framed.committed(), oneByOne.committed()) << stroke.name;
      EXPECT_EQ(framed.cornerJoins(), oneByOne.cornerJoins()) << stroke.name;
    }
  }
}

}  // namespace ink
