// Counts from ratios of lengths: refused past what a sampling can hold rather than cast
// (undefined behaviour), in the helper and in the samplers that use it.
#include "wcmps/geometry/bed_piece.hpp"
#include "wcmps/geometry/polyline.hpp"
#include "wcmps/geometry/whole_count.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace wcmps;
using namespace wcmps::geometry;

TEST(WholeCount, RefusesWhatNoSamplingHolds) {
  EXPECT_EQ(wholeCount(12.0, "t"), 12);
  EXPECT_EQ(wholeCount(-1.0, "t"), -1);
  EXPECT_THROW((void)wholeCount(7.1e19, "t"), std::invalid_argument);
  EXPECT_THROW((void)wholeCount(std::numeric_limits<double>::infinity(), "t"), std::invalid_argument);
  EXPECT_THROW((void)wholeCount(std::nan(""), "t"), std::invalid_argument);
}

TEST(WholeCount, SamplersRefuseAbsurdSpacings) {
  const LinePiece line(Vec2(0.0, 0.0), Vec2(1.0, 0.0));
  EXPECT_EQ(line.sample(0.25).size(), 5u);
  EXPECT_THROW((void)line.sample(1e-20), std::invalid_argument);
  Polyline p;
  p.points = {Vec2(0.0, 0.0), Vec2(1.0, 0.0)};
  EXPECT_EQ(p.resample(0.5).size(), 3u);
  EXPECT_THROW((void)p.resample(1e-300), std::invalid_argument);
}
