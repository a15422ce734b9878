// The steady hydraulics of the paper's scenes at the coarse level, so that a change
// that makes them worse turns ctest red (the accuracy battery, scripts/accuracy, is
// the full measurement; these are its cheapest rows):
//  - the 45° ogee at dl = 10 mm (ogee45_H100, 3 s): the discharge coefficient
//    C = q / H_e^1.5 from the time-mean surface at the head gauge over 2-3 s;
//  - the curved bed at dl = 40 mm (curvedBed_q1115, 10 s): the time-mean upstream depth
//    at its gauge over 7-10 s against the paper's 0.447 m.
// The ogee runs the project's default scheme and the paper's (walls on the bed line) and
// asserts a bound the default meets with margin and the paper's layout misses, so
// the test tells the two apart; on the curved bed the two differ by less than the
// run-to-run noise at 40 mm (below), so only the default is bounded. Measured on this
// machine (one thread):
//   ogee45 coarse: C = 2.046 default (the conservative gradient; 1.87-1.90 with the
//   symmetric form, runs differing only in the start), 1.676 paper (WES about 2.27 at this
//   H_e/H_d);
//   curved bed coarse: upstream depth 0.4523 m default (0.4728 m with the symmetric form),
//   0.4832 m paper (0.447 measured).
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/geometry/bed_curve.hpp"
#include "wcmps/io/probe_writer.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace wcmps;

namespace {
// Time-mean surface elevation at station x over [t0, end].
double meanSurface(const std::string& scene, std::vector<std::string> overrides, double x, double t0) {
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/" + scene + ".toml"), overrides);
  Solver solver(c, buildParticles(c));
  double sum = 0.0, next = t0;
  int samples = 0;
  while (solver.time() < c.endTime) {
    const auto failure = solver.step();
    if (failure) {
      ADD_FAILURE() << scene << " went unstable at t = " << failure->time << ": " << failure->reason;
      return NAN;
    }
    if (solver.time() >= next) {
      const double eta = surfaceElevation(solver.particles(), x, c.spacing);
      if (std::isfinite(eta)) sum += eta, ++samples;
      next += 0.01;
    }
  }
  return samples > 0 ? sum / samples : NAN;
}

double dischargeCoefficient(double eta, double q, double weirHeight) {
  const double v = q / (eta + weirHeight);
  const double he = eta + v * v / (2.0 * 9.81);
  return q / std::pow(he, 1.5);
}
}  // namespace

TEST(Hydraulics, Ogee45CoarseDischargeCoefficient) {
  const double q = 0.031, weirHeight = 0.075, gauge = -0.125;
  const double cDefault = dischargeCoefficient(meanSurface("ogee45_H100", {"particles.spacing=0.01"}, gauge, 2.0), q, weirHeight);
  const double cPaper =
      dischargeCoefficient(meanSurface("ogee45_H100", {"particles.spacing=0.01", "mps.scheme=\"paper\""}, gauge, 2.0), q, weirHeight);
  std::printf("[ ogee45 coarse ] C = %.3f default, %.3f paper\n", cDefault, cPaper);
  // Bounds: the default above 1.95 (measured 2.046, a margin of 0.1, about the run-to-run
  // noise at this spacing; the symmetric form's 1.87-1.90 fails it), the paper's scheme
  // below 1.80 (1.676).
  EXPECT_GT(cDefault, 1.95);
  EXPECT_LT(cPaper, 1.80) << "the paper's layout no longer loses the half spacing of head: redo this bound";
}

TEST(Hydraulics, CurvedBedCoarseUpstreamDepth) {
  // The gauge at x = -1.5 m, where the stand-in hump's bed is 1.2 mm above the floor.
  const CaseConfig c = loadCase(test::sourcePath("mpsCases/curvedBed_q1115.toml"));
  const double gauge = -1.5, bed = c.bed->bedHeight(gauge), target = 0.447;
  const double dDefault = meanSurface("curvedBed_q1115", {"particles.spacing=0.04"}, gauge, 7.0) - bed;
  std::printf("[ curved bed coarse ] upstream depth %.4f m (paper's measurement %.3f m)\n", dDefault, target);
  // Measured with the symmetric form: 0.4646 m (+3.9 %) without the inlet's start ramp and 0.4728 m
  // (+5.8 %) with it, so the 3 s time mean at this resolution moves by about 8 mm with
  // the start alone (the 2 m pool sloshes); the paper's layout gave 0.4832 m (+8.1 %),
  // too close to that noise to be told apart here, so it is not run.
  // Bound: 4 % (critical-flow theory 0.459 m is +2.7 %); measured +1.2 % with the default
  // (the conservative gradient), +5.8 % with the symmetric form.
  EXPECT_LT(std::abs(dDefault / target - 1.0), 0.04);
}
