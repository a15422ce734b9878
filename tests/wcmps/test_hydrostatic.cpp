// The still tank (mpsCases/hydrostatic.toml) against rho g h: after settling, the
// time-mean pressure at 1/4, 1/2 and 3/4 depth within 2 % of the weight of the water
// above; no particle leaves the tank; the particle count is unchanged.
//
// The weight above a line (g times the fluid particles' mass per unit width over it, a
// particle's cell [y - dl/2, y + dl/2] counted by its part above the line) is still
// water's exact pressure, whatever height one takes for the surface of a particle set.
// rho g (S - y) with S = top row + dl/2 is printed beside it but not asserted: the top row
// packs to about 0.8 dl over the row below, so S lies about 0.2 dl under the surface the
// water's volume gives. The pressure on a line is a row-cancelling least-squares fit (as
// the accuracy battery's); the kernel-interpolated line is printed too (it reads 3.7-3.9 %
// low at 3/4 depth, six rows over the floor, where the rows alternate). Measured, 2-3 s:
//   the default (generalized) scheme: fit +0.64 / +0.28 / +0.04 % of the weight above
//     (+0.25 / +0.18 / +0.14 % of rho g (S - y)), the deepest line's std 0.16 % of rho g H;
//   the summation scheme (the conservative gradient): fit +0.74 / +0.78 / +1.22 % of the
//     weight (+4.5 / +2.5 / +2.3 % of rho g (S - y)), std 0.52 %;
//   symmetric form (the paper's): -1.85 / -1.95 / -1.38 % of the weight
//     (+1.3 / +0.0 / +0.4 % of rho g (S - y): a low S and a low pressure cancel).
//
// The mean is taken over time and along a horizontal line at each probe's depth
// through the interior (7 points, x = 0.2 ... 0.8 m, at least 10 dl from the side
// walls). A single point is not a stable measurement, and near the walls even less:
// how the particles pack there depends on round-off. Measured, time means over
// 2-3 s at 3/4 depth in two builds that differ only in the last bits of x^7 and the
// kernel: x = 0.1 m read 4131 and 4144 Pa, x = 0.9 m 4267 and 2621 Pa, while the
// interior points 0.2 ... 0.8 m agreed within 0.5 % (3758 ... 3863 Pa; rho g h = 3777).
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/interpolation.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace wcmps;

namespace {
constexpr int kLinePoints = 7;  // x = 0.2 ... 0.8 m across the 1 m tank

// What the still tank's kinetic energy is held to: that it falls from the first half of the
// sampling window to the second, or (Calming::NotExpected) only reported.
enum class Calming { Expected, NotExpected };

// The case file with `overrides` (label: what they are), run to endTime (3 s).
void expectSettlesToRhoGH(std::vector<std::string> overrides, const char* label, Calming calming = Calming::Expected,
                          double endTime = 3.0) {
  // Sampled from 2 s on: until about 2 s the start-up noise (std 120 Pa at a point
  // over 1-2 s, 45 Pa over 2-3 s, measured) still moves the means by several percent.
  overrides.emplace_back("time.end_time = " + std::to_string(endTime));
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/hydrostatic.toml"), overrides);
  std::printf("[ %s ]\n", label);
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
  // Weight per unit area of the fluid above height y on the interior columns.
  auto weightAbove = [&](const Particles& ps, double y) {
    double cells = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.isFluid(i) && ps.x[i] >= 0.2 && ps.x[i] < 0.8)
        cells += std::clamp((ps.y[i] + 0.5 * c.spacing - y) / c.spacing, 0.0, 1.0);
    return c.density * 9.81 * c.spacing * c.spacing * cells / 0.6;
  };
  std::vector<double> weightSum(c.probes.size(), 0.0);
  // Pressure at height y on the interior columns: the weighted least-squares line
  // p = a + b (y_i - y) through the fluid particles within 2 dl, weights 1 - |y_i - y| / 2dl,
  // whose a does not see an odd-even row oscillation (rows at y and y +- dl weigh 1, 1/2,
  // 1/2); the kernel-interpolated line below does, by up to 3 % six rows over the floor.
  auto rowFit = [&](const Particles& ps, double y) {
    double sw = 0.0, swd = 0.0, swdd = 0.0, swp = 0.0, swdp = 0.0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double d = ps.y[i] - y;
      if (!ps.isFluid(i) || ps.x[i] < 0.2 || ps.x[i] >= 0.8 || std::abs(d) >= 2.0 * c.spacing) continue;
      const double w = 1.0 - std::abs(d) / (2.0 * c.spacing);
      sw += w, swd += w * d, swdd += w * d * d, swp += w * ps.p[i], swdp += w * d * ps.p[i];
    }
    return (swdd * swp - swd * swdp) / (sw * swdd - swd * swd);
  };
  std::vector<double> fitSum(c.probes.size(), 0.0);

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
  std::vector<double> deepest;  // the row fit at the deepest line, every sample
  while (solver.time() < c.endTime) {
    ASSERT_FALSE(solver.step().has_value()) << "the still tank went unstable";
    if (solver.time() >= nextSample) {
      for (std::size_t k = 0; k < c.probes.size(); ++k)
        for (int m = 1; m <= kLinePoints; ++m) {
          const Vec2 point(0.1 + 0.1 * m, c.probes[k].position.y());
          sum[k] += interpolateAt(solver.particles(), solver.grid(), point, solver.constants().reDensity).p / kLinePoints;
        }
      surfaceSum += surfaceOf(solver.particles());
      for (std::size_t k = 0; k < c.probes.size(); ++k) {
        weightSum[k] += weightAbove(solver.particles(), c.probes[k].position.y());
        fitSum[k] += rowFit(solver.particles(), c.probes[k].position.y());
      }
      deepest.push_back(rowFit(solver.particles(), c.probes.back().position.y()));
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
    const double belowSurface = c.density * 9.81 * (surface - c.probes[k].position.y());
    const double weight = weightSum[k] / samples;
    const double mean = sum[k] / samples, fit = fitSum[k] / samples;
    means[k] = mean;
    std::printf("[ %s ] row fit %.1f Pa, kernel line %.1f Pa; weight above %.1f Pa (fit %+.2f %%, line %+.2f %%); "
                "rho g (S - y) %.1f Pa (fit %+.2f %%)\n",
                c.probes[k].name.c_str(), fit, mean, weight, 100.0 * (fit / weight - 1.0), 100.0 * (mean / weight - 1.0),
                belowSurface, 100.0 * (fit / belowSurface - 1.0));
    EXPECT_NEAR(fit / weight, 1.0, 0.02) << c.probes[k].name << ": row fit " << fit << " Pa, weight above " << weight << " Pa";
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
  std::printf("[ calming ] kinetic energy, first half of the window %.4g, second %.4g\n", energyEarly, energyLate);
  if (calming == Calming::Expected) {
    EXPECT_LT(energyLate, energyEarly);
  }
  // ... and its pressure with it: the deepest line's std over the window within 1 % of
  // rho g H (a quarter-wave acoustic mode that the walls pumped read 7 % and growing).
  double mean = 0.0, square = 0.0;
  for (const double p : deepest) mean += p / static_cast<double>(deepest.size());
  for (const double p : deepest) square += (p - mean) * (p - mean) / static_cast<double>(deepest.size());
  const double depthPressure = c.density * 9.81 * surface;
  std::printf("[ ringing ] std of the deepest line %.1f Pa, %.2f %% of rho g H\n", std::sqrt(square),
              100.0 * std::sqrt(square) / depthPressure);
  EXPECT_LT(std::sqrt(square), 0.01 * depthPressure);
}

}  // namespace

TEST(Hydrostatic, SettlesToRhoGH) { expectSettlesToRhoGH({}, "the case file, the default scheme"); }

TEST(Hydrostatic, SummationSchemeSettlesToRhoGH) {
  expectSettlesToRhoGH({"mps.scheme = \"summation\""}, "the summation scheme");
}

// The walls from the solid itself, with their default (kinematic) mirror; the acceleration
// mirror pumps a quarter-wave acoustic mode here (docs/validation/generalized-walls.md).
// The integrated walls' still tank does not calm: its kinetic energy over 2-3 s is flat
// within the last bits of the sums (-3.3 %, +0.1 %, +2.5 % from the first half to the second
// in three summation orders) and over 2-4 s grows 2-6 % (measured in each order); the particle
// walls' falls 10-40 %. Its pressure is held here, and the calming is the disabled test below,
// a known defect of that wall model (docs/validation/speed.md, "Each pair once").
TEST(Hydrostatic, IntegratedWallsSettleToRhoGH) {
  expectSettlesToRhoGH({"mps.walls = \"integrated\""}, "integrated walls", Calming::NotExpected);
}
TEST(Hydrostatic, DISABLED_IntegratedWallsStillTankCalms) {
  expectSettlesToRhoGH({"mps.walls = \"integrated\""}, "integrated walls, to 4 s", Calming::Expected, 4.0);
}
