// The still tank (mpsCases/hydrostatic.toml) against rho g h: after settling, the
// time-mean pressure at 1/4, 1/2 and 3/4 depth within 3 %; no particle leaves the
// tank; the particle count is unchanged.
//
// Depth is measured from the still-water surface of the particle set: the top
// fluid row plus half a spacing (each particle stands for a dl x dl cell; with
// wall particles on y = 0 the water fills dl/2 ... top + dl/2).
#include "test_support.hpp"
#include "wcmps/interpolation.hpp"
#include "wcmps/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace wcmps;

TEST(Hydrostatic, SettlesToRhoGH) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/hydrostatic.toml"));
  Particles initial = buildParticles(c);
  const std::size_t fluidCount = initial.count(Kind::Fluid);
  double top = -1e9;
  for (std::size_t i = 0; i < initial.size(); ++i)
    if (initial.isFluid(i)) top = std::max(top, initial.y[i]);
  const double surface = top + 0.5 * c.spacing;

  Solver solver(c, std::move(initial));
  const double settle = 1.0, sampleEvery = 0.005;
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
        sum[k] += interpolateAt(solver.particles(), solver.grid(), c.probes[k].position, solver.constants().reDensity).p;
      ++samples;
      (solver.time() < 0.5 * (settle + c.endTime) ? energyEarly : energyLate) += kineticEnergy(solver.particles());
      nextSample += sampleEvery;
    }
  }
  ASSERT_GT(samples, 100);
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    const double expected = c.density * 9.81 * (surface - c.probes[k].position.y());
    const double mean = sum[k] / samples;
    EXPECT_NEAR(mean / expected, 1.0, 0.03) << c.probes[k].name << ": mean " << mean << " Pa, rho g h " << expected << " Pa";
  }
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
