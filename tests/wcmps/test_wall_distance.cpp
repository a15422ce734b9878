// The R-tree wall distance of the through-the-wall check against the plain scan
// over every segment (fluidSideDistance), on the scenes with the most wall
// segments and on a sharp-cornered tank, at random points near and far from walls.
#include "test_support.hpp"
#include "wcmps/case/case_loader.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/wall_distance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace wcmps;

TEST(WallDistance, MatchesThePlainScanOverEverySegment) {
  for (const char* scene : {"ogee45_H100", "ogee60_H100", "curvedBed_q0375", "damBreak", "channel"}) {
    SCOPED_TRACE(scene);
    const CaseConfig c = loadCase(test::sourcePath(std::string("mpsCases/") + scene + ".toml"));
    const WallDistance fast(c.walls);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ux(c.domain.min.x(), c.domain.max.x());
    std::uniform_real_distribution<double> uy(c.domain.min.y(), c.domain.max.y());
    int checked = 0, near = 0;
    for (int k = 0; k < 20000; ++k) {
      const Vec2 p(ux(rng), uy(rng));
      const double expected = fluidSideDistance(c.walls, p);
      const double got = fast.fluidSide(p);
      // Equal distances to two walls may pick either; the magnitude is the same.
      ASSERT_NEAR(std::abs(got), std::abs(expected), 1e-12) << "at (" << p.x() << ", " << p.y() << ")";
      if (std::abs(expected) > 1e-9) {
        EXPECT_EQ(got > 0.0, expected > 0.0) << "side at (" << p.x() << ", " << p.y() << ")";
        ++checked;
        if (std::abs(expected) < 3.0 * c.spacing) ++near;
      }
    }
    EXPECT_GT(checked, 19000);
    EXPECT_GT(near, 50);  // the band the check acts in is sampled
  }
}
