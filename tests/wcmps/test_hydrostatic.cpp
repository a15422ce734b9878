// The still tank (mpsCases/hydrostatic.toml) against rho g h: after settling, the
// time-mean pressure at 1/4, 1/2 and 3/4 depth within 3 %; no particle leaves the
// tank; the particle count is unchanged.
//
// The mean is taken over time and along a horizontal line at each probe's depth
// through the interior (7 points, x = 0.2 ... 0.8 m, at least 10 dl from the side
// walls). A single point is not a stable measurement, and near the walls even less:
// how the particles pack there depends on round-off. Measured, time means over
// 2-3 s at 3/4 depth in two builds that differ only in the last bits of x^7 and the
// kernel: x = 0.1 m read 4131 and 4144 Pa, x = 0.9 m 4267 and 2621 Pa, while the
// interior points 0.2 ... 0.8 m agreed within 0.5 % (3758 ... 3863 Pa; rho g h = 3777).
#include "test_support.hpp"
#include "wcmps/interpolation.hpp"
#include "wcmps/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace wcmps;

namespace {
constexpr int kLinePoints = 7;  // x = 0.2 ... 0.8 m across the 1 m tank
}

TEST(Hydrostatic, SettlesToRhoGH) {
  // Sampled over 2-3 s: until about 2 s the start-up noise (std 120 Pa at a point
  // over 1-2 s, 45 Pa over 2-3 s, measured) still moves the means by several percent.
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/hydrostatic.toml"), {"time.end_time = 3.0"});
  Particles initial = buildParticles(c);
  const std::size_t fluidCount = initial.count(Kind::Fluid);
  // The surface the pressure is measured against: the time-mean top of the interior
  // columns (x = 0.2 ... 0.8 m) + dl/2 over the sampling window. The top row settles
  // lower than it starts (measured 7.5 mm, 0.37 dl, in the first second at dl = 0.02):
  // the free-surface row has p = 0 and packs closer to the row below.
  auto surfaceOf = [&](const Particles& ps) {
    const int columns = static_cast<int>(std::lround(0.6 / c.spacing));
    std::vector<double> tops(static_cast<std::size_t>(columns), -1e9);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i) || ps.x[i] < 0.2 || ps.x[i] >= 0.8) continue;
      auto& t = tops[std::min(static_cast<std::size_t>((ps.x[i] - 0.2) / c.spacing), tops.size() - 1)];
      t = std::max(t, ps.y[i]);
    }
    double sum = 0.0;
    int counted = 0;
    for (const double t : tops)
      if (t > -1e8) sum += t, ++counted;
    return sum / counted + 0.5 * c.spacing;
  };
  double surfaceSum = 0.0;

  Solver solver(c, std::move(initial));
  const double settle = 2.0, sampleEvery = 0.005;
  std::vector<double> sum(c.probes.size(), 0.0);
  int samples = 0;
  auto kineticEnergy = [](const Particles& ps) {
    double e = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.isFluid(i)) e += 0.5 * ps.velocity(i).squaredNorm();
    return e;
  };
  double energyEarly = 0.0, energyLate = 0.0;  // summed over the two halves of the window
  double nextSample = settle;
  while (solver.time() < c.endTime) {
    ASSERT_FALSE(solver.step().has_value()) << "the still tank went unstable";
    if (solver.time() >= nextSample) {
      for (std::size_t k = 0; k < c.probes.size(); ++k)
        for (int m = 1; m <= kLinePoints; ++m) {
          const Vec2 point(0.1 + 0.1 * m, c.probes[k].position.y());
          sum[k] += interpolateAt(solver.particles(), solver.grid(), point, solver.constants().reDensity).p / kLinePoints;
        }
      surfaceSum += surfaceOf(solver.particles());
      ++samples;
      (solver.time() < 0.5 * (settle + c.endTime) ? energyEarly : energyLate) += kineticEnergy(solver.particles());
      nextSample += sampleEvery;
    }
  }
  ASSERT_GT(samples, 100);
  const double surface = surfaceSum / samples;
  std::printf("[ surface ] %.4f m (time mean of the interior columns' top + dl/2)\n", surface);
  std::vector<double> means(c.probes.size());
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    const double expected = c.density * 9.81 * (surface - c.probes[k].position.y());
    const double mean = sum[k] / samples;
    means[k] = mean;
    std::printf("[ %s ] line mean %.1f Pa, rho g h %.1f Pa\n", c.probes[k].name.c_str(), mean, expected);
    EXPECT_NEAR(mean / expected, 1.0, 0.03) << c.probes[k].name << ": mean " << mean << " Pa, rho g h " << expected << " Pa";
  }
  // The hydrostatic gradient between the shallowest and the deepest line, reported
  // (it does not depend on where the surface is taken to be). Measured 1.023-1.027
  // rho g in the two builds above: the gradient operator (9) normalised by n0 on a
  // packing that is not the lattice. Bounded by the per-depth checks, not asserted
  // on its own.
  const double gradient = (means.back() - means.front()) / (c.probes.front().position.y() - c.probes.back().position.y());
  std::printf("[ gradient ] %.1f Pa/m, rho g %.1f Pa/m\n", gradient, c.density * 9.81);
  const Particles& ps = solver.particles();
  EXPECT_EQ(ps.count(Kind::Fluid), fluidCount);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.isFluid(i)) continue;
    EXPECT_GT(ps.x[i], 0.0);
    EXPECT_LT(ps.x[i], 1.0);
    EXPECT_GT(ps.y[i], 0.0);
    EXPECT_LT(ps.y[i], 0.7);
  }
  // Still water calms down: the start-up noise decays (it does not feed itself, as it
  // does with the Minimum gradient form).
  EXPECT_LT(energyLate, energyEarly);
}
