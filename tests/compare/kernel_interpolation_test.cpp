// MPS kernel interpolation in-process: the lattice constant n0, the inferred
// spacing, Shepard values of a linear field, and the water fraction at a flat
// still pool, with and without a wall floor.
#include "crossing.hpp"
#include "kernel_interpolator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace mpsvof;

namespace {

// A pool of `rows` particle rows on 0 < x < width: level rows * d.
ParticleSet pool(double d, int columns, int rows, bool wall) {
  ParticleSet s;
  for (int i = 0; i < columns; ++i) {
    const double x = (i + 0.5) * d;
    for (int j = 0; j < rows; ++j) {
      s.position.push_back({x, (j + 0.5) * d});
      s.kind.push_back(ParticleKind::Fluid);
    }
    if (wall)
      for (int j = 1; j <= 3; ++j) {
        s.position.push_back({x, (0.5 - j) * d});
        s.kind.push_back(j == 1 ? ParticleKind::Wall : ParticleKind::Dummy);
      }
  }
  for (const auto& p : s.position) {
    s.u.push_back(0.5 + 2.0 * p.y);
    s.v.push_back(-0.3 * p.x);
    s.pressure.push_back(9810.0 * (rows * d - p.y));
  }
  return s;
}

// Surface elevation on the vertical at x, searched from y = top down in steps of d/8.
double surfaceAt(const KernelInterpolator& k, double x, double top, double d) {
  std::vector<Point2> pts;
  std::vector<double> h;
  for (double y = top; y > 0.0; y -= d / 8.0) {
    pts.push_back({x, y});
    h.push_back(y);
  }
  const auto f = k.sample(pts, {});
  const auto c = topmostCrossing(h, f.fraction);
  EXPECT_EQ(c.state, ColumnCrossing::State::Surface);
  return c.height;
}

}  // namespace

TEST(KernelInterpolation, LatticeNumberDensityIsTheKernelIntegral) {
  // ∫ (1 - r/re)^3 dA over the disc = 2π re² ∫0^1 (1-s)^3 s ds = π re² / 10 (unit spacing).
  for (double re : {2.1, 3.1}) EXPECT_NEAR(latticeNumberDensity(re), std::numbers::pi * re * re / 10.0, 1e-3) << re;
}

TEST(KernelInterpolation, SpacingIsInferredFromTheLattice) {
  EXPECT_NEAR(medianNearestNeighbourDistance(pool(0.013, 30, 20, true)), 0.013, 1e-12);
}

TEST(KernelInterpolation, ShepardRecoversALinearFieldInsideTheWater) {
  const double d = 0.01;
  const auto s = pool(d, 60, 60, false);
  const KernelInterpolator k(s, d, 2.1);
  std::vector<Point2> pts;
  for (double y = 0.1; y <= 0.5; y += 0.0137) pts.push_back({0.3 + 0.0031, y});
  const auto f = k.sample(pts, {.velocity = true, .pressure = true});
  double worstU = 0.0, worstP = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    worstU = std::max(worstU, std::abs(f.u[i] - (0.5 + 2.0 * pts[i].y)));
    worstP = std::max(worstP, std::abs(f.p[i] - 9810.0 * (0.6 - pts[i].y)));
    // Between 0.93 and 1 (capped) in the bulk, with the point's place in the lattice cell.
    EXPECT_GT(f.fraction[i], 0.9);
    EXPECT_TRUE(f.inside[i]);
  }
  // Shepard is exact for constants only: a linear field comes back off by its
  // gradient times the offset of the kernel's weighted centroid from the point,
  // under 0.05 Δl anywhere in a full lattice (0.027 Δl measured).
  EXPECT_LT(worstU, 2.0 * 0.05 * d);
  EXPECT_LT(worstP, 9810.0 * 0.05 * d);
  std::cout << "[ measured ] linear field in the bulk: max |du| = " << worstU << " m/s, max |dp| = " << worstP
            << " Pa (d = " << d << " m)\n";
}

TEST(KernelInterpolation, FlatPoolLevelWithinHalfASpacing) {
  const double d = 0.02;
  for (bool wall : {false, true}) {
    const auto s = pool(d, 40, 15, wall);  // level 0.30
    const KernelInterpolator k(s, d, 2.1);
    double worst = 0.0;
    for (double offset : {0.0, 0.25, 0.5, 0.75})
      worst = std::max(worst, std::abs(surfaceAt(k, 0.4 + offset * d, 0.5, d) - 0.30));
    EXPECT_LT(worst, 0.5 * d) << "wall floor " << wall;
    std::cout << "[ measured ] flat pool, wall floor " << wall << ": max |level error| = " << worst / d
              << " spacings\n";
  }
}

TEST(KernelInterpolation, FractionIsWaterBesideAWallAndAirAbove) {
  const double d = 0.02;
  const auto s = pool(d, 40, 15, true);
  const KernelInterpolator k(s, d, 2.1);
  const auto f = k.sample({{0.4, 0.5 * d}, {0.4, 0.0}, {0.4, 0.40}, {5.0, 0.1}}, {.pressure = true, .pressureWithWall = true});
  EXPECT_GT(f.fraction[0], 0.95);  // half a spacing above the wall row's top: water
  EXPECT_GT(f.fraction[1], 0.5);   // on the bed line itself
  EXPECT_EQ(f.fraction[2], 0.0);   // five spacings above the surface
  EXPECT_FALSE(f.inside[3]);       // far outside the particles
  EXPECT_TRUE(f.inside[0]);
}
