// The steady hydraulics of the paper's scenes at the coarse level, so that a change
// that makes them worse turns ctest red (the accuracy battery, scripts/accuracy, is
// the full measurement; these are its cheapest rows):
//  - the 45° ogee at dl = 10 mm (ogee45_H100, 3 s): the discharge coefficient
//    C = q / H_e^1.5 from the time-mean surface at the head gauge over 2-3 s;
//  - the curved bed at dl = 40 mm (curvedBed_q1115, 10 s): the time-mean upstream depth
//    at its gauge over 7-10 s against the paper's 0.447 m.
// The ogee runs the default scheme (generalized), the summation scheme and the paper's
// (walls on the bed line): the default is held to WES on both sides, the summation scheme
// to the bound its conservative gradient meets and the paper's layout misses, so the test
// tells the three apart; on the curved bed only the default is bounded (the schemes differ
// there by less than the run-to-run noise at 40 mm, below). Measured on this machine (one
// thread):
//   ogee45 coarse: C = 2.259 generalized (+1.0 % of WES 2.236 at its H_e/H_d = 1.15), 2.046
//   summation (the conservative gradient; 1.87-1.90 with the symmetric form, runs differing
//   only in the start), 1.676-1.696 paper;
//   curved bed coarse: upstream depth 0.4305 m generalized, 0.4523 m summation (0.4728 m
//   with the symmetric form), 0.4832 m paper (0.447 measured).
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
  const double q = 0.031, weirHeight = 0.075, gauge = -0.125, designHead = 0.05;
  auto coefficient = [&](const char* scheme) {
    return dischargeCoefficient(
        meanSurface("ogee45_H100", {"particles.spacing=0.01", std::string("mps.scheme=\"") + scheme + "\""}, gauge, 2.0), q,
        weirHeight);
  };
  const double cDefault = coefficient("generalized"), cSummation = coefficient("summation"), cPaper = coefficient("paper");
  // WES C = 2.20 (H_e/H_d)^0.12 at the default's own H_e (study/scenes.py wes_coefficient).
  const double cWes = 2.20 * std::pow(std::pow(q / cDefault, 2.0 / 3.0) / designHead, 0.12);
  std::printf("[ ogee45 coarse ] C = %.3f generalized (WES %.3f: %+.1f %%), %.3f summation, %.3f paper\n", cDefault, cWes,
              100.0 * (cDefault / cWes - 1.0), cSummation, cPaper);
  // Bounds: the default within 3 % of WES (the accuracy battery's target at the case
  // spacing; measured +1.0 % here at twice it); the summation scheme above 1.95 (2.046, a
  // margin of 0.1, about its run-to-run noise at this spacing; the symmetric form's
  // 1.87-1.90 fails it); the paper's scheme below 1.80 (1.696).
  EXPECT_NEAR(cDefault / cWes, 1.0, 0.03);
  EXPECT_GT(cSummation, 1.95);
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
  // Bound: 4 % (critical-flow theory 0.459 m is +2.7 %); measured -3.7 % with the default
  // (generalized; -1.9 % at the case's 20 mm, docs/validation/generalized-walls.md), +1.2 %
  // with the summation scheme, +5.8 % with the symmetric form.
  EXPECT_LT(std::abs(dDefault / target - 1.0), 0.04);
}
