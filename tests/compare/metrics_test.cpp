// The metric definitions on curves whose answers are known in closed form.
#include "metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using mpsvof::computeMetrics;

namespace {
std::vector<double> ramp(std::size_t n) {
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = 0.1 * static_cast<double>(i);
  return y;
}
}  // namespace

TEST(Metrics, ConstantOffsetGivesRmseBiasAndMaxErrorEqualToTheOffset) {
  const auto ref = ramp(11);  // 0 .. 1
  std::vector<double> model = ref;
  const double c = 0.25;
  for (double& v : model) v += c;
  const auto m = computeMetrics(model, ref);
  EXPECT_EQ(m.n, 11u);
  EXPECT_NEAR(*m.rmse, c, 1e-14);
  EXPECT_NEAR(*m.bias, c, 1e-14);
  EXPECT_NEAR(*m.maxAbsError, c, 1e-14);
  EXPECT_NEAR(*m.nrmse, c / 1.0, 1e-14);  // reference range 1
  // R² = 1 - n c² / Σ(r - r̄)²; for r = 0, 0.1, .., 1: Σ(r - 0.5)² = 1.1
  EXPECT_NEAR(*m.r2, 1.0 - 11 * c * c / 1.1, 1e-12);
}

TEST(Metrics, IdenticalCurvesArePerfect) {
  const auto ref = ramp(5);
  const auto m = computeMetrics(ref, ref);
  EXPECT_EQ(*m.rmse, 0.0);
  EXPECT_EQ(*m.r2, 1.0);
  EXPECT_EQ(*m.maxAbsError, 0.0);
}

TEST(Metrics, AlternatingErrorHasZeroBiasButFullRmse) {
  const auto ref = ramp(4);
  std::vector<double> model = ref;
  for (std::size_t i = 0; i < model.size(); ++i) model[i] += (i % 2 ? -0.1 : 0.1);
  const auto m = computeMetrics(model, ref);
  EXPECT_NEAR(*m.bias, 0.0, 1e-15);
  EXPECT_NEAR(*m.rmse, 0.1, 1e-15);
  EXPECT_NEAR(*m.maxAbsError, 0.1, 1e-15);
}

TEST(Metrics, PointsWithoutAValueOnEitherSideAreNotCompared) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> ref = {0.0, 1.0, nan, 3.0, 4.0};
  const std::vector<double> model = {0.5, nan, 2.0, 3.5, 4.5};
  const auto m = computeMetrics(model, ref);
  EXPECT_EQ(m.n, 3u);
  EXPECT_NEAR(*m.rmse, 0.5, 1e-15);
  EXPECT_NEAR(*m.nrmse, 0.5 / 4.0, 1e-15);
}

TEST(Metrics, NothingToCompareGivesOnlyTheCount) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto m = computeMetrics({nan, 1.0}, {2.0, nan});
  EXPECT_EQ(m.n, 0u);
  EXPECT_FALSE(m.rmse);
  EXPECT_FALSE(m.r2);
}

TEST(Metrics, ConstantReferenceHasNoR2OrNormalisedRmse) {
  const auto m = computeMetrics({1.0, 2.0, 3.0}, {2.0, 2.0, 2.0});
  EXPECT_EQ(m.n, 3u);
  EXPECT_NEAR(*m.rmse, std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_FALSE(m.r2);
  EXPECT_FALSE(m.nrmse);
}
