// The 0.5-crossing searches on hand-made columns.
#include "crossing.hpp"

#include <gtest/gtest.h>

#include <vector>

using mpsvof::ColumnCrossing;

TEST(Crossing, TopmostCrossingInterpolatesBetweenTheBracketingSamples) {
  const std::vector<double> h = {1.0, 0.9, 0.8, 0.7};
  const std::vector<double> f = {0.0, 0.2, 0.8, 1.0};
  const auto c = mpsvof::topmostCrossing(h, f);
  ASSERT_EQ(c.state, ColumnCrossing::State::Surface);
  EXPECT_NEAR(c.height, 0.85, 1e-12);
}

TEST(Crossing, UpperInterfaceWinsOverAnAirPocketBelow) {
  const std::vector<double> h = {1.0, 0.8, 0.6, 0.4, 0.2};
  const std::vector<double> f = {0.0, 1.0, 0.0, 1.0, 1.0};  // water, air pocket, water
  const auto c = mpsvof::topmostCrossing(h, f);
  ASSERT_EQ(c.state, ColumnCrossing::State::Surface);
  EXPECT_NEAR(c.height, 0.9, 1e-12);
}

TEST(Crossing, DryAndSubmergedColumnsAreTold) {
  const std::vector<double> h = {1.0, 0.5, 0.0};
  EXPECT_EQ(mpsvof::topmostCrossing(h, std::vector<double>{0.0, 0.1, 0.4}).state, ColumnCrossing::State::Dry);
  EXPECT_EQ(mpsvof::topmostCrossing(h, std::vector<double>{0.6, 1.0, 1.0}).state, ColumnCrossing::State::Submerged);
}

TEST(Crossing, FrontIsTheFarthestWaterToAirCrossing) {
  const std::vector<double> s = {0.0, 1.0, 2.0, 3.0, 4.0};
  const std::vector<double> f = {1.0, 0.0, 1.0, 0.5, 0.0};  // a drop ahead of a gap
  double at = -1.0;
  ASSERT_TRUE(mpsvof::lastCrossing(s, f, at));
  EXPECT_NEAR(at, 3.0, 1e-12);
  EXPECT_FALSE(mpsvof::lastCrossing(s, std::vector<double>{0, 0, 0, 0, 0}, at));   // dry
  EXPECT_FALSE(mpsvof::lastCrossing(s, std::vector<double>{1, 1, 1, 1, 1}, at));   // beyond the line
}
