// The curved-bed stand-in (method §5, Geometry, "Curved bed").
#include "wcmps/geometry/hump.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wcmps::geometry {
namespace {

TEST(Hump, CrestIsTheSpecHeightAndLevel) {
  const Hump hump;
  EXPECT_DOUBLE_EQ(hump.bedHeight(0.0), 0.30);
  EXPECT_DOUBLE_EQ(hump.bedSlope(0.0), 0.0);
  EXPECT_DOUBLE_EQ(hump.joint(Hump::kCrest).y(), 0.30);
  for (double x = -2.10; x <= 1.50; x += 0.01) EXPECT_LE(hump.bedHeight(x), 0.30);
}

TEST(Hump, ReachesAreTheSpecLengthsAndAlmostFlat) {
  const Hump hump;
  EXPECT_DOUBLE_EQ(hump.xMin(), -2.10);
  EXPECT_DOUBLE_EQ(hump.xMax(), 1.50);
  // exp(-(2.1/0.45)^2/2) and exp(-(1.5/0.24)^2/2): the tails are not cut off.
  EXPECT_NEAR(hump.bedHeight(-2.10), 5.5993e-6, 1e-10);
  EXPECT_NEAR(hump.bedHeight(1.50), 9.881e-10, 1e-13);
  EXPECT_LT(std::abs(hump.bedSlope(-2.10)), 1e-4);
  EXPECT_LT(std::abs(hump.bedSlope(1.50)), 1e-7);
}

TEST(Hump, FlanksHaveTheirOwnWidths) {
  const Hump hump;
  const double e = std::exp(-0.5);
  // One sigma from the crest the Gaussian is H e^-1/2 with slope -+H/sigma e^-1/2.
  EXPECT_NEAR(hump.bedHeight(-0.45), 0.30 * e, 1e-15);
  EXPECT_NEAR(hump.bedSlope(-0.45), 0.30 / 0.45 * e, 1e-15);
  EXPECT_NEAR(hump.bedHeight(0.24), 0.30 * e, 1e-15);
  EXPECT_NEAR(hump.bedSlope(0.24), -0.30 / 0.24 * e, 1e-15);
}

TEST(Hump, CrestJointIsSmooth) {
  const Hump hump;
  const BedPiece& up = *hump.pieces()[0];
  const BedPiece& down = *hump.pieces()[1];
  EXPECT_LT((up.end() - down.start()).norm(), 1e-15);
  EXPECT_LT((up.tangent(up.length()) - down.tangent(0.0)).norm(), 1e-12);
  EXPECT_NEAR(up.slope(0.0), down.slope(0.0), 1e-15);
}

}  // namespace
}  // namespace wcmps::geometry
