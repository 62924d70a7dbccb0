// Accuracy and economy of the online fitter on the recorded strokes.
#include <cstdio>

#include <gtest/gtest.h>

#include "core/stroke/online_fitter.hpp"
#include "native_tests/stroke/path_distance.hpp"
#include "native_tests/support/corpus.hpp"

namespace ink {

namespace {

void expectEverySampleWithin(double tolerance) {
  for (const auto& name : test::drawnStrokeNames()) {
    const auto& samples = test::corpus().at(name);
    FitSettings settings;
    settings.tolerance = tolerance;
    OnlineFitter fitter = test::fitOnline(samples, settings);
    ASSERT_GT(fitter.committedSegments(), 0u) << name;
    // The nearest point is found by a numerical search: allow it a hair of slack.
    EXPECT_LE(test::worstDistance(fitter.committed(), samples), tolerance + 1e-6)
        << name << " at tolerance " << tolerance;
  }
}

}  // namespace

TEST(OnlineFitter, every_sample_lies_within_tolerance_1) { expectEverySampleWithin(1.0); }
TEST(OnlineFitter, every_sample_lies_within_tolerance_half) { expectEverySampleWithin(0.5); }
TEST(OnlineFitter, every_sample_lies_within_tolerance_3) { expectEverySampleWithin(3.0); }

TEST(OnlineFitter, batch_fit_is_within_tolerance_too) {
  for (const auto& name : test::drawnStrokeNames()) {
    const auto& samples = test::corpus().at(name);
    StrokePath batch = fitBatch(samples, FitSettings{}, PressureCurve{}, Device::Pen);
    EXPECT_LE(test::worstDistance(batch, samples), 1.0 + 1e-6) << name;
  }
}

TEST(OnlineFitter, segment_count_within_a_quarter_of_the_batch_fit) {
  for (double tolerance : {0.5, 1.0, 3.0}) {
    for (const auto& name : test::drawnStrokeNames()) {
      const auto& samples = test::corpus().at(name);
      FitSettings settings;
      settings.tolerance = tolerance;
      OnlineFitter fitter = test::fitOnline(samples, settings);
      std::size_t batch = fitBatch(samples, settings, PressureCurve{}, Device::Pen).segmentCount();
      double ratio = double(fitter.committedSegments()) / double(batch);
      std::printf("  tolerance %.1f %-10s online %3zu batch %3zu ratio %.3f\n", tolerance,
                  name.c_str(), fitter.committedSegments(), batch, ratio);
      EXPECT_LE(ratio, 1.25) << name << " at tolerance " << tolerance;
    }
  }
}

}  // namespace ink
