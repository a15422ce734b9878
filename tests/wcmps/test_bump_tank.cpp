// Still water over a semicircular bump on the floor of a closed tank: the wall models
// against rho g (S - y) where the bed is curved on the scale of the kernel, as on an ogee
// crest (its radii 2, 10, 25 mm against r_e = 10.5 mm at the case spacing). Bumps of radius
// R = 2.1 dl (the number density's r_e at today's default) and 2.4 times that, dl = 0.01 m,
// 0.30 m of water. After settling, the time-mean pressure of the fluid particles within
// 2 dl of the bump's surface over its top (within 60 degrees of the vertical), against
// rho g (S - y) with S the time-mean top of the water away from the bump + dl/2; and the
// first row's distance from the bump surface (the geometry layout puts it at dl/2: a gap
// is water held off the bed).
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

using namespace wcmps;

namespace {

constexpr double kDl = 0.01, kWidth = 0.6, kDepth = 0.3, kCentre = 0.3;

std::string bumpTankCase(double radius, const std::string& mps) {
  std::ostringstream s;
  s << "name = \"bump_tank\"\n[particles]\nspacing = " << kDl << "\n[turbulence]\nmodel = \"none\"\n"
    << "[mps]\n" << mps << "\n[eos]\nu_max = 2.43\nratio = 10.0\n[time]\nend_time = 2.0\noutput_interval = 0.1\n"
    << "[[walls]]\nname = \"tank\"\nfluid_side = \"left\"\npoints = [[0.0, 0.45], [0.0, 0.0]";
  const int pieces = 36;
  for (int k = 0; k <= pieces; ++k) {
    const double a = std::numbers::pi * (1.0 - static_cast<double>(k) / pieces);
    s << ", [" << kCentre + radius * std::cos(a) << ", " << radius * std::sin(a) << "]";
  }
  s << ", [" << kWidth << ", 0.0], [" << kWidth << ", 0.45]]\n"
    << "[[fluid]]\nmin = [0.0, 0.0]\nmax = [" << kWidth << ", " << kDepth << "]\nclip_to_walls = true\nhydrostatic = true\n";
  return s.str();
}

struct BumpReading {
  double pressureError = 0.0;  // time mean of p / rho g (S - y) - 1 over the rows near the bump
  double firstRowGap = 0.0;    // mean distance of the first row from the bump surface, in dl
  int samples = 0;
};

BumpReading settleOverBump(double radius, const std::string& mps, const char* label) {
  const CaseConfig c = loadCaseText(bumpTankCase(radius, mps), "bump_tank.toml");
  Solver solver(c, buildParticles(c));
  const double settle = 1.5, rho = c.density, g = 9.81;
  double ratioSum = 0.0, gapSum = 0.0, surfaceSum = 0.0;
  long ratioCount = 0, gapCount = 0;
  BumpReading r;
  double next = settle;
  while (solver.time() < c.endTime) {
    EXPECT_FALSE(solver.step().has_value()) << "the bump tank went unstable";
    if (solver.time() < next) continue;
    next += 0.01;
    const Particles& ps = solver.particles();
    double top = 0.0;
    int columns = 0;
    for (double x0 : {0.05, 0.1, 0.5, 0.55}) {
      double t = -1.0;
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (ps.isFluid(i) && std::abs(ps.x[i] - x0) < 0.5 * kDl) t = std::max(t, ps.y[i]);
      if (t > 0.0) top += t, ++columns;
    }
    const double surface = top / columns + 0.5 * kDl;
    surfaceSum += surface;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.isFluid(i)) continue;
      const double dx = ps.x[i] - kCentre, dy = ps.y[i], d = std::hypot(dx, dy) - radius;
      if (d < 0.0 || d > 2.0 * kDl || dy < 0.5 * std::hypot(dx, dy)) continue;  // within 60 deg of the vertical
      ratioSum += ps.p[i] / (rho * g * (surface - ps.y[i]));
      ++ratioCount;
      if (d < kDl) gapSum += d / kDl, ++gapCount;
    }
    ++r.samples;
  }
  r.pressureError = ratioSum / std::max(1L, ratioCount) - 1.0;
  r.firstRowGap = gapSum / std::max(1L, gapCount);
  std::printf("[ bump R = %.3f m, %s ] S %.4f m; rows within 2 dl: p / rho g (S - y) - 1 = %+.2f %%; first row %.2f dl off the bed\n",
              radius, label, surfaceSum / r.samples, 100.0 * r.pressureError, r.firstRowGap);
  return r;
}

// The generalized walls with each fluid neighbour's pressure acceleration carrying its
// pressure into the solid, and the preset itself, whose walls take the fitted extension
// (measured -0.06 %; -0.93 % with particle_volume = "nominal").
const std::string kGeneralized = "scheme = \"generalized\"\nwall_pressure = \"generalized\"";
const std::string kFitted = "scheme = \"generalized\"";

}  // namespace

// The first row sits dl/2 from the bed in the geometry layout, both wall models: no gap.
void expectNoGap(const BumpReading& r) { EXPECT_NEAR(r.firstRowGap, 0.5, 0.1) << "first row off the bump, in dl"; }

// The rows next to the bump within 1 % of rho g (S - y), no gap.
void expectHeldWithinOnePercent(double radius, const std::string& mps, const char* label) {
  const BumpReading r = settleOverBump(radius, mps, label);
  EXPECT_LT(std::abs(r.pressureError), 0.01);
  expectNoGap(r);
}

// Generalized walls (wall_pressure = "generalized"): the rows next to the curved bed carry the
// hydrostatic pressure within 1 % (measured +0.13 % at R = 2.1 dl, +0.41 % at 5.04 dl; with
// every particle at the lattice's volume, particle_volume = "nominal": -0.90 and -0.39 %).
TEST(BumpTank, GeneralizedWallsSmallBump) { expectHeldWithinOnePercent(2.1 * kDl, kGeneralized, "generalized"); }
TEST(BumpTank, GeneralizedWallsLargeBump) { expectHeldWithinOnePercent(5.04 * kDl, kGeneralized, "generalized"); }
TEST(BumpTank, FittedWallPressureSmallBump) { expectHeldWithinOnePercent(2.1 * kDl, kFitted, "fitted"); }

// The walls from the solid itself (walls = "integrated"): no wall particles (measured +0.37 %
// at R = 2.1 dl, -0.10 % at 5.04 dl with the kinematic mirror; +0.62 / +0.33 % with the
// acceleration mirror).
const std::string kIntegrated = kFitted + "\nwalls = \"integrated\"";
TEST(BumpTank, IntegratedWallsSmallBump) { expectHeldWithinOnePercent(2.1 * kDl, kIntegrated, "integrated"); }
TEST(BumpTank, IntegratedWallsLargeBump) { expectHeldWithinOnePercent(5.04 * kDl, kIntegrated, "integrated"); }

// Today's default (dummy layers, EOS pressure) does not reach 1 % here: measured +1.88 %
// and +1.72 %, the bed rows over-pressed by the EOS wall lattice. The bound below is that
// reading's regression guard, not the target: the target is the generalized walls' above.
TEST(BumpTank, DummyLayersSmallBump) {
  const BumpReading r = settleOverBump(2.1 * kDl, "", "dummy layers");
  EXPECT_LT(std::abs(r.pressureError), 0.025);
  expectNoGap(r);
}
TEST(BumpTank, DummyLayersLargeBump) {
  const BumpReading r = settleOverBump(5.04 * kDl, "", "dummy layers");
  EXPECT_LT(std::abs(r.pressureError), 0.025);
  expectNoGap(r);
}
