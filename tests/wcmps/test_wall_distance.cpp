// The R-tree wall distance (the project's one wall distance) against the plain scan
// over every segment of every wall, written out here as the reference: the scenes with
// the most wall segments and a sharp-cornered tank, at random points near and far from
// walls, and points exactly as near to two walls, where the case's wall order decides.
#include "test_support.hpp"
#include "wcmps/case/case_loader.hpp"
#include "wcmps/geometry/polyline.hpp"
#include "wcmps/wall_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace wcmps;

namespace {
// Every wall's polyline scanned whole; the first wall in file order wins a tie.
double plainScan(const std::vector<WallSpec>& walls, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity(), chosen = best;
  for (const auto& w : walls) {
    const double d = geometry::Polyline{w.points}.signedDistance(p) * (w.fluidOnLeft ? 1.0 : -1.0);
    if (std::abs(d) < best) {
      best = std::abs(d);
      chosen = d;
    }
  }
  return chosen;
}

WallSpec wall(std::vector<Vec2> points, bool fluidOnLeft) {
  WallSpec w;
  w.points = std::move(points);
  w.fluidOnLeft = fluidOnLeft;
  return w;
}
}  // namespace

TEST(WallDistance, EqualsThePlainScanOverEverySegment) {
  for (const char* scene : {"ogee45_H100", "ogee60_H100", "curvedBed_q0375", "damBreak", "channel"}) {
    SCOPED_TRACE(scene);
    const CaseConfig c = loadCase(test::sourcePath(std::string("mpsCases/") + scene + ".toml"));
    const WallDistance fast(c.walls);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(c.domain.min.x(), c.domain.max.x());
    std::uniform_real_distribution<double> uy(c.domain.min.y(), c.domain.max.y());
    int near = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec2 p(ux(rng), uy(rng));
      const double expected = plainScan(c.walls, p);
      ASSERT_EQ(fast.fluidSide(p), expected) << "at (" << p.x() << ", " << p.y() << ")";
      if (std::abs(expected) < 3.0 * c.spacing) ++near;
    }
    EXPECT_GT(near, 50);  // the band the solver's check acts in is sampled
  }
}

TEST(WallDistance, TwoEquallyNearWallsGiveTheFirstWallsSide) {
  // A floor (fluid above) and a second floor 0.2 m below it (fluid above too): half-way
  // between, both are 0.1 m away, the first says solid side (-0.1), the second fluid
  // side (+0.1). The one listed first decides.
  const WallSpec floor = wall({{0.0, 0.0}, {1.0, 0.0}}, true);
  const WallSpec below = wall({{0.0, -0.2}, {1.0, -0.2}}, true);
  const Vec2 between(0.5, -0.1);
  EXPECT_EQ(WallDistance({floor, below}).fluidSide(between), plainScan({floor, below}, between));
  EXPECT_EQ(WallDistance({below, floor}).fluidSide(between), plainScan({below, floor}, between));
  EXPECT_DOUBLE_EQ(WallDistance({floor, below}).fluidSide(between), -0.1);
  EXPECT_DOUBLE_EQ(WallDistance({below, floor}).fluidSide(between), 0.1);
  // A wall of many collinear pieces: every vertex a tie of two segments.
  std::vector<Vec2> pieces;
  for (int i = 0; i <= 40; ++i) pieces.emplace_back(0.025 * i, 0.0);
  const std::vector<WallSpec> fine{wall(pieces, true), wall({{0.0, 0.3}, {1.0, 0.3}}, false)};
  const WallDistance fast(fine);
  for (int i = 0; i <= 40; ++i)
    for (const double y : {0.15, -0.01, 0.02}) {
      const Vec2 p(0.025 * i, y);
      EXPECT_EQ(fast.fluidSide(p), plainScan(fine, p)) << "at (" << p.x() << ", " << p.y() << ")";
    }
  EXPECT_TRUE(std::isinf(WallDistance({}).fluidSide(Vec2(0.0, 0.0))));
}
