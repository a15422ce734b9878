// The continuity-carried pressure (physics/pressure_evolution.hpp): a uniform compression
// raises p by rho0 c0^2 |div u| dt in the interior, and still water under its hydrostatic
// pressure stays as it is (the diffusion leaves rho0 g h alone). A thin sheet stretched along
// itself reads as expanding under the kernel sum and not through the corrective matrix
// (divergence_correction). With the conservative
// gradient's adjoint divergence an inviscid free block keeps its kinetic plus elastic energy;
// with the MPS divergence beside that gradient it does not.
#include "wcmps/physics/pressure_evolution.hpp"
#include "wcmps/physics/free_surface.hpp"
#include "wcmps/physics/pressure_term.hpp"
#include "wcmps/lattice_constants.hpp"
#include "wcmps/operators.hpp"

#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace wcmps;
using test::kDl;

namespace {
bool interior(const Particles& ps, std::size_t i, int n, int m) {
  const double x = ps.x[i] / kDl, y = ps.y[i] / kDl;
  return ps.isFluid(i) && x >= 3 && x <= n - 4 && y >= 3 && y <= m - 4;
}

// The number density evolvePressure reads (the solver's number density sweep leaves it).
void fillNumberDensity(test::Scene& s) {
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.n[i] = numberDensity(s.ps, s.grid, i, s.k.reDensity);
}

// rho0 = 1000 kg/m^3, c0 = 20 m/s, tension kept, delta = 0.1.
PressureEvolutionSettings settings() {
  PressureEvolutionSettings s;
  s.eos.c0 = 20.0;
  s.eos.clampNegative = false;
  return s;
}
}  // namespace

TEST(PressureEvolution, UniformCompressionRaisesThePressureByRhoC2DivUDt) {
  for (const bool slope : {false, true}) {
    test::Scene s = test::makeScene(16, 12, 0.0, false);
    const double a = 0.5, dt = 1e-4;  // u = -a (x, y): div u = -2a
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.u[i] = -a * s.ps.x[i], s.ps.v[i] = -a * s.ps.y[i];
    const std::vector<double> pOld(s.ps.size(), 0.0);
    PressureEvolutionSettings set = settings();
    set.slopeDivergence = slope;
    fillNumberDensity(s);
    evolvePressure(s.ps, s.list, s.k, set, dt, pOld, s.scratch);
    int checked = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!interior(s.ps, i, 16, 12)) continue;
      EXPECT_NEAR(s.ps.p[i], 1000.0 * 400.0 * 2.0 * a * dt, 1e-9) << "particle " << i << (slope ? " (slope)" : " (MPS)");
      ++checked;
    }
    EXPECT_GT(checked, 40);
  }
}

namespace {
// Kinetic plus elastic energy per unit mass, sum_i |u_i|^2 / 2 + p_i^2 / (2 rho0^2 c0^2), of a
// free block (corrected: with divergence_correction's fit beside the block's surface and its
// adjoint pressure pairs) (jittered lattice, random velocities of 0.3 m/s, p = 0 at the start, no gravity,
// no walls, no diffusion) after `steps` kick-drift-kick steps with the conservative gradient
// and the continuity-carried pressure, as a fraction of the start's energy.
double energyDrift(bool slopeDivergence, int steps, double courant, bool corrected = false) {
  test::Scene s = test::makeScene(14, 14, 0.15, false);
  PressureEvolutionSettings set = settings();
  set.eos.c0 = 10.0;
  set.diffusion = 0.0;
  set.sprayFraction = 0.0;  // the divergence alone: the block's corners are not spray
  set.slopeDivergence = slopeDivergence;
  set.divergenceCorrection = corrected;
  const double rho0 = set.eos.rho0, c0 = set.eos.c0, dt = courant * kDl / c0;
  std::mt19937 rng(3);
  std::normal_distribution<double> speed(0.0, 0.3);
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.u[i] = speed(rng), s.ps.v[i] = speed(rng), s.ps.p[i] = 0.0;
  const double cell = s.k.reLaplacian + kDl;
  auto relist = [&] {
    s.grid.update(s.ps);
    s.list.build(s.ps, s.grid, cell);
    s.scratch.resize(s.ps.size());
    fillNumberDensity(s);
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.surface[i] = isFreeSurface(s.ps.n[i], s.k.density.n0, 0.97) ? 1 : 0;
  };
  auto kick = [&] {
    pressureAcceleration(s.ps, s.list, s.k, rho0,
                         PressureSettings{.form = PressureGradientForm::Conservative, .anisotropyCorrected = corrected}, s.scratch);
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.u[i] += 0.5 * dt * s.scratch.px[i], s.ps.v[i] += 0.5 * dt * s.scratch.py[i];
  };
  auto energy = [&] {
    double e = 0.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      e += 0.5 * (s.ps.u[i] * s.ps.u[i] + s.ps.v[i] * s.ps.v[i]) + 0.5 * s.ps.p[i] * s.ps.p[i] / (rho0 * rho0 * c0 * c0);
    return e;
  };
  relist();
  const double start = energy();
  for (int step = 0; step < steps; ++step) {
    // u half a step, then x and p a whole step with that u (p's rate the mean of its rates
    // at the old and the new positions: time-symmetric), then u the other half.
    kick();
    std::vector<double> pOld = s.ps.p;
    evolvePressure(s.ps, s.list, s.k, set, 0.5 * dt, pOld, s.scratch);
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.x[i] += dt * s.ps.u[i], s.ps.y[i] += dt * s.ps.v[i];
    relist();
    pOld = s.ps.p;
    evolvePressure(s.ps, s.list, s.k, set, 0.5 * dt, pOld, s.scratch);
    kick();
  }
  return (energy() - start) / start;
}
}  // namespace

TEST(PressureEvolution, AdjointDivergenceKeepsTheEnergyOfAnInviscidBlock) {
  const double slope = energyDrift(true, 400, 0.1), slopeHalf = energyDrift(true, 800, 0.05);
  const double mps = energyDrift(false, 400, 0.1), mpsHalf = energyDrift(false, 800, 0.05);
  std::printf("energy change over 0.4 c0/dl: adjoint divergence %+.2e (%+.2e at dt/2), MPS divergence %+.2e (%+.2e at dt/2)\n",
              slope, slopeHalf, mps, mpsHalf);
  EXPECT_LT(std::abs(slope), 3e-3);
  EXPECT_LT(std::abs(slopeHalf), 0.35 * std::abs(slope));
  EXPECT_GT(std::abs(mps), 10.0 * std::abs(slope));
  EXPECT_GT(std::abs(mpsHalf), 0.8 * std::abs(mps));
  const double corrected = energyDrift(true, 400, 0.1, true), correctedHalf = energyDrift(true, 800, 0.05, true);
  std::printf("corrected divergence with its adjoint pressure term %+.2e (%+.2e at dt/2)\n", corrected, correctedHalf);
  EXPECT_LT(std::abs(corrected), 3e-3);
  EXPECT_LT(std::abs(correctedHalf), 0.35 * std::abs(corrected));
}

TEST(PressureEvolution, StillWaterKeepsItsHydrostaticPressure) {
  test::Scene s = test::makeScene(16, 12, 0.2, true, 0.5 * kDl);
  const double surface = 12 * kDl;
  std::vector<double> pOld(s.ps.size());
  for (std::size_t i = 0; i < s.ps.size(); ++i) pOld[i] = 1000.0 * 9.81 * (surface - s.ps.y[i]);
  fillNumberDensity(s);
  PressureEvolutionSettings set = settings();
  set.sprayFraction = 0.0;  // the diffusion alone: the block's top corners are not spray
  evolvePressure(s.ps, s.list, s.k, set, 1e-3, pOld, s.scratch);
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (s.ps.isFluid(i)) {
      EXPECT_NEAR(s.ps.p[i], pOld[i], 1e-9 * pOld[i]) << "particle " << i;
    }
  }
}

// Spray has the atmosphere's pressure: a particle alone, a few spacings off a block, carrying
// 5 kPa, gets 0; the block's interior keeps what its divergence gives it.
TEST(PressureEvolution, SprayHasTheAtmospheresPressure) {
  test::Scene s = test::makeScene(10, 10, 0.0, false);
  s.ps.add(Kind::Fluid, Vec2(16 * kDl, 5 * kDl));  // 7 spacings off the block's right edge
  const std::size_t lone = s.ps.size() - 1;
  s.grid.update(s.ps);
  s.list.build(s.ps, s.grid, s.k.reLaplacian + kDl);
  s.scratch.resize(s.ps.size());
  fillNumberDensity(s);
  std::vector<double> pOld(s.ps.size(), 5000.0);
  evolvePressure(s.ps, s.list, s.k, settings(), 1e-4, pOld, s.scratch);
  int interiorKept = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (s.ps.id[i] == lone) {
      EXPECT_EQ(s.ps.p[i], 0.0) << "the lone particle";
    }
    if (interior(s.ps, i, 10, 10)) {
      EXPECT_NEAR(s.ps.p[i], 5000.0, 1e-9);  // at rest, uniform pressure: nothing changes it
      ++interiorKept;
    }
  }
  EXPECT_GT(interiorKept, 10);
}

// density_diffusion_reach = "interior": a block at rest on a wall under its hydrostatic
// pressure, its top row carrying 200 Pa more. With the diffusion everywhere the top row's
// excess spreads into the rows below; with it only between particles not flagged free
// surface, every surface particle keeps what its divergence (zero at rest) gives it.
TEST(PressureEvolution, InteriorDiffusionLeavesTheSurfaceRowsToTheirOwnDivergence) {
  test::Scene s = test::makeScene(16, 12, 0.0, true, 0.5 * kDl);
  const double surface = 12 * kDl, topRow = 11.5 * kDl;
  std::vector<double> pOld(s.ps.size(), 0.0);
  fillNumberDensity(s);
  int flagged = 0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    if (!s.ps.isFluid(i)) continue;
    pOld[i] = 1000.0 * 9.81 * (surface - s.ps.y[i]) + (s.ps.y[i] > topRow - 0.1 * kDl ? 200.0 : 0.0);
    s.ps.surface[i] = isFreeSurface(s.ps.n[i], s.k.density.n0, 0.97) ? 1 : 0;
    flagged += s.ps.surface[i];
  }
  ASSERT_GT(flagged, 16);  // the top row at least
  for (const bool interiorOnly : {false, true}) {
    PressureEvolutionSettings set = settings();
    set.sprayFraction = 0.0;
    set.diffusionInterior = interiorOnly;
    evolvePressure(s.ps, s.list, s.k, set, 1e-3, pOld, s.scratch);
    double surfaceChange = 0.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (s.ps.isFluid(i) && s.ps.surface[i] != 0) surfaceChange = std::max(surfaceChange, std::abs(s.ps.p[i] - pOld[i]));
    if (interiorOnly) {
      EXPECT_EQ(surfaceChange, 0.0);
    } else {
      EXPECT_GT(surfaceChange, 1.0) << "the diffusion everywhere moves the top row's excess";
    }
  }
}

// divergence_correction (corrected_divergence.hpp): a sheet three rows deep, free above and
// below, stretched along itself without divergence, u = a (x, -y). The kernel's moments in the
// strip are anisotropic, so the kernel divergence reads the stretching as an expansion and the
// pressure falls; through M^-1 the divergence of a linear field is zero, under the MPS weight
// over 2.1 dl and under the preset's Wendland weight over 3.5 dl, wider than the sheet.
TEST(PressureEvolution, CorrectedDivergenceReadsAStretchedSheetAsIncompressible) {
  for (const bool wendland : {false, true}) {
    for (const bool slope : {false, true}) {
      test::Scene s = test::makeScene(30, 3, 0.0, false);
      if (wendland) {
        s.k.shape = KernelShape::Wendland;
        s.k.reDensity = 3.5 * kDl;
        s.k.density = latticeConstants(kDl, s.k.reDensity, KernelShape::Wendland);
        s.list.build(s.ps, s.grid, s.k.reDensity + kDl);
      }
      const double a = 2.0, dt = 1e-4;
      fillNumberDensity(s);
      for (std::size_t i = 0; i < s.ps.size(); ++i) {
        s.ps.u[i] = a * s.ps.x[i], s.ps.v[i] = -a * s.ps.y[i];
        s.ps.surface[i] = isFreeSurface(s.ps.n[i], s.k.density.n0, 0.97) ? 1 : 0;
      }
      const std::vector<double> pOld(s.ps.size(), 0.0);
      double correctedLargest = 0.0, kernelMin = 0.0;
      int checked = 0;
      for (const bool corrected : {false, true}) {
        PressureEvolutionSettings set = settings();
        set.slopeDivergence = slope;
        set.sprayFraction = 0.0;
        set.diffusion = 0.0;  // the divergence alone
        set.divergenceCorrection = corrected;
        evolvePressure(s.ps, s.list, s.k, set, dt, pOld, s.scratch);
        for (std::size_t i = 0; i < s.ps.size(); ++i) {
          const double x = s.ps.x[i] / kDl;
          if (x < 5 || x > 24) continue;  // away from the sheet's ends
          if (corrected) {
            correctedLargest = std::max(correctedLargest, std::abs(s.ps.p[i]));
            ++checked;
          } else {
            kernelMin = std::min(kernelMin, s.ps.p[i]);
          }
        }
      }
      const double scale = 1000.0 * 400.0 * a * dt;  // rho0 c0^2 |du/dx| dt
      std::printf("%s weight, %s divergence: stretched sheet's pressure, kernel %.3g, corrected %.3g of rho0 c0^2 a dt\n",
                  wendland ? "Wendland 3.5 dl" : "MPS 2.1 dl", slope ? "slope" : "MPS", kernelMin / scale,
                  correctedLargest / scale);
      EXPECT_LT(kernelMin, -0.1 * scale) << "the kernel divergence reads an expansion";
      EXPECT_LT(correctedLargest, 1e-9 * scale);
      EXPECT_GT(checked, 40);
    }
  }
}

// divergence_correction's walls (corrected_divergence.hpp, closeWalls): a sheet three rows deep
// sliding along a wall at 1 m/s reads no divergence from it; the same sheet closing in on the
// wall at 0.1 m/s reads a compression in its bottom rows, as the kernel sum does.
TEST(PressureEvolution, CorrectedDivergenceReadsAWallsApproachAndNotASlide) {
  test::Scene s = test::makeScene(30, 3, 0.0, true, 0.5 * kDl);
  fillNumberDensity(s);
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.surface[i] = isFreeSurface(s.ps.n[i], s.k.density.n0, 0.97) ? 1 : 0;
  const std::vector<double> pOld(s.ps.size(), 0.0);
  PressureEvolutionSettings set = settings();
  set.slopeDivergence = true;
  set.sprayFraction = 0.0;
  set.diffusion = 0.0;
  set.divergenceCorrection = true;
  const double dt = 1e-4;
  for (const bool closing : {false, true}) {
    for (std::size_t i = 0; i < s.ps.size(); ++i)
      if (s.ps.isFluid(i)) s.ps.u[i] = closing ? 0.0 : 1.0, s.ps.v[i] = closing ? -0.1 : 0.0;
    evolvePressure(s.ps, s.list, s.k, set, dt, pOld, s.scratch);
    double bottomMin = INFINITY, largest = 0.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      const double x = s.ps.x[i] / kDl;
      if (!s.ps.isFluid(i) || x < 4 || x > 25) continue;
      largest = std::max(largest, std::abs(s.ps.p[i]));
      if (s.ps.y[i] < kDl) bottomMin = std::min(bottomMin, s.ps.p[i]);
    }
    if (closing) {
      EXPECT_GT(bottomMin, 0.0) << "the bottom row closing in on the wall is compressed";
    } else {
      EXPECT_LT(largest, 1e-9) << "a slide along the wall is no divergence";
    }
  }
}
