// The walls' share of the sums from the solid itself (wcmps/solid_share.hpp): on a flat wall
// equal to the dummy lattice's sums, near every scene's bed equal to a finer quadrature of the
// exact solid (with the same flat-wall correction), so that the table and its interpolation
// are what they claim.
#include "test_support.hpp"
#include "wcmps/lattice_constants.hpp"
#include "wcmps/solid_share.hpp"
#include "wcmps/wall_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace wcmps;

namespace {

struct Deviation {
  double n = 0, s = 0, m = 0, g = 0, nL = 0, mxxm = 0;
};

// The largest field differences of two shares, each over its scale: n and nL over n0, s
// over slope / dl, M over slope, g over n0 / dl (the full lattice's magnitudes).
void widen(Deviation& d, const SolidShare& a, const SolidShare& b, double n0, double slope, double dl) {
  d.n = std::max(d.n, std::abs(a.n - b.n) / n0);
  d.nL = std::max(d.nL, std::abs(a.nLaplacian - b.nLaplacian) / n0);
  d.s = std::max({d.s, std::abs(a.sx - b.sx) * dl / slope, std::abs(a.sy - b.sy) * dl / slope});
  d.m = std::max({d.m, std::abs(a.mxx - b.mxx) / slope, std::abs(a.mxy - b.mxy) / slope,
                  std::abs(a.myy - b.myy) / slope});
  d.g = std::max({d.g, std::abs(a.gx - b.gx) * dl / n0, std::abs(a.gy - b.gy) * dl / n0});
}

SolidShareSettings settingsOf(const CaseConfig& c) {
  return {.spacing = c.spacing, .reDensity = c.reDensityMetres(), .reLaplacian = c.reLaplacianMetres(),
          .layerShift = c.cellShift(), .shape = c.kernel};
}

}  // namespace

// Along a flat floor the table is the dummy lattice: a particle over a column at any height
// in reach (the lattice rows and between them) reads the layers' sums, for the preset's kernel
// (Wendland, 3.5 dl) and today's default's (MPS weight, 2.1 / 3.1 dl). What is left is the
// bilinear interpolation's error on the grid of dl/8, h^2/8 times the sums' curvature across
// the wall, larger for the narrower MPS weight (the bounds are about 1.5 times what was measured).
TEST(SolidShare, FlatWallEqualsTheDummyLattice) {
  const double dl = 0.01;
  const std::vector<WallSpec> floor{{"floor", {Vec2(-1.0, 0.0), Vec2(1.0, 0.0)}, true}};
  struct Kernel {
    KernelShape shape;
    double reD, reL, boundN, boundG;
  };
  for (const Kernel& k : {Kernel{KernelShape::Wendland, 3.5, 3.5, 1e-3, 1.2e-3}, Kernel{KernelShape::Mps, 2.1, 3.1, 3.3e-3, 6.5e-3}}) {
    const SolidShareSettings s{.spacing = dl, .reDensity = k.reD * dl, .reLaplacian = k.reL * dl, .layerShift = 0.5, .shape = k.shape};
    const SolidShareTable table(floor, s);
    const LatticeConstants lattice = latticeConstants(dl, k.reD * dl, k.shape);
    Deviation d;
    for (double height : {0.5, 0.8, 1.0, 1.5, 1.77, 2.5, 3.2})
      for (double x : {-0.3, 0.0013, 0.25}) {
        const SolidShare a = table.at(x, height * dl), b = table.flatLattice(height * dl);
        widen(d, a, b, lattice.n0, lattice.slope, dl);
        EXPECT_NEAR(a.distance, height * dl, 1e-6);
        EXPECT_NEAR(a.ny, 1.0, 1e-6);
      }
    std::printf("[ flat wall, r_e %.1f / %.1f dl ] largest difference from the dummy lattice: n %.1e, s %.1e, M %.1e, g %.1e, n_lap %.1e\n",
                k.reD, k.reL, d.n, d.s, d.m, d.g, d.nL);
    EXPECT_LT(d.n, k.boundN);
    EXPECT_LT(d.nL, k.boundN);
    EXPECT_LT(d.s, 1e-3);
    EXPECT_LT(d.m, 1e-3);
    EXPECT_LT(d.g, k.boundG);
  }
}

// The curvature of the offset curve through a point (the kinematic mirror's kappa): 0 over a
// flat wall, 1 / (R + d) beside a convex circle of radius R and -1 / (R - d) inside a concave
// one, read from the table at distances d of 0.5-3 dl. The arcs are polylines of 1.2 mm
// segments (about a WES crest's) and the stencil dl/2 reads them as the curves they sample;
// what is left (1.4 % at most, measured) is the stencil's and the facets' error.
TEST(SolidShare, CurvatureOfTheOffsetCurve) {
  const double dl = 0.01, radius = 0.05;
  const SolidShareSettings s{.spacing = dl, .reDensity = 3.5 * dl, .reLaplacian = 3.5 * dl, .layerShift = 0.5,
                             .shape = KernelShape::Wendland};
  // An arc of a circle over 0-2.5 rad, counter-clockwise (its left is the inside).
  auto arc = [](double r, bool fluidOutside) {
    WallSpec w{"arc", {}, !fluidOutside};
    const int segments = static_cast<int>(std::ceil(2.5 * r / 1.2e-3));
    for (int k = 0; k <= segments; ++k) {
      const double a = 2.5 * k / segments;
      w.points.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return w;
  };
  const SolidShareTable flat({{"floor", {Vec2(-0.2, 0.0), Vec2(0.2, 0.0)}, true}}, s);
  const SolidShareTable convex({arc(radius, true)}, s);
  const SolidShareTable concave({arc(2.0 * radius, false)}, s);
  double worst = 0.0;
  for (double d : {0.5, 1.0, 2.0, 3.0})
    for (double angle : {0.6, 1.1, 1.6, 1.9}) {
      const double c = std::cos(angle), sn = std::sin(angle);
      EXPECT_NEAR(flat.at(0.1 * c, d * dl).curvature, 0.0, 1e-6);
      const double out = convex.at((radius + d * dl) * c, (radius + d * dl) * sn).curvature;
      const double in = concave.at((2.0 * radius - d * dl) * c, (2.0 * radius - d * dl) * sn).curvature;
      worst = std::max({worst, std::abs(out * (radius + d * dl) - 1.0), std::abs(-in * (2.0 * radius - d * dl) - 1.0)});
    }
  std::printf("[ offset curves of R = 5 / 10 dl ] largest relative error of the curvature %.1e\n", worst);
  EXPECT_LT(worst, 0.03);
}

// Near each scene's bed (the WES crests with their 2, 10 and 25 mm radii, the curved bed, the
// still tank's corners), at random points on the fluid side within r_e, the table against a
// quadrature four times finer at each point (about 40 points a wall and three beside each
// corner that turns by more than 20 degrees).
class SolidShareNearBeds : public ::testing::TestWithParam<const char*> {};

TEST_P(SolidShareNearBeds, MatchesAFinerQuadrature) {
  const CaseConfig c = loadCase(test::sourcePath(std::string("mpsCases/") + GetParam() + ".toml"), {"mps.scheme=\"generalized\""});
  const SolidShareTable table(c.walls, settingsOf(c));
  const LatticeConstants lattice = latticeConstants(c.spacing, c.reDensityMetres(), c.kernel);
  const WallDistance walls(c.walls);
  std::mt19937 random(7);
  Deviation d;
  int samples = 0;
  // Points at random along each wall (by length) and beside each of its corners, at random
  // heights on the fluid side within r_e.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto sample = [&](const Vec2& p) {
    if (walls.fluidSide(p) < 0.3 * c.spacing) return;  // behind this wall or another
    widen(d, table.at(p.x(), p.y()), table.direct(p.x(), p.y(), 32), lattice.n0, lattice.slope, c.spacing);
    ++samples;
  };
  for (const WallSpec& w : c.walls) {
    std::vector<double> length{0.0};
    for (std::size_t k = 1; k < w.points.size(); ++k) length.push_back(length.back() + (w.points[k] - w.points[k - 1]).norm());
    for (int m = 0; m < 40; ++m) {
      const double at = unit(random) * length.back();
      const std::size_t k = static_cast<std::size_t>(std::upper_bound(length.begin(), length.end(), at) - length.begin());
      const std::size_t seg = std::clamp<std::size_t>(k, 1, w.points.size() - 1);
      const Vec2 a = w.points[seg - 1], b = w.points[seg];
      if ((b - a).norm() < 1e-12) continue;
      const Vec2 t = (b - a).normalized(), n = w.fluidOnLeft ? Vec2(-t.y(), t.x()) : Vec2(t.y(), -t.x());
      sample(a + (at - length[seg - 1]) / (b - a).norm() * (b - a) + (0.3 + unit(random) * (c.reDensity - 0.3)) * c.spacing * n);
    }
    for (std::size_t k = 1; k + 1 < w.points.size(); ++k) {
      const Vec2 in = w.points[k] - w.points[k - 1], out = w.points[k + 1] - w.points[k];
      if (in.norm() < 1e-12 || out.norm() < 1e-12 || in.normalized().dot(out.normalized()) > std::cos(0.35)) continue;  // turns < 20 deg
      for (int m = 0; m < 3; ++m) {
        const double angle = 2.0 * 3.141592653589793 * unit(random), r = (0.3 + 1.7 * unit(random)) * c.spacing;
        sample(w.points[k] + r * Vec2(std::cos(angle), std::sin(angle)));
      }
    }
  }
  std::printf("[ %s: %d points ] largest difference from the finer quadrature: n %.1e, s %.1e, M %.1e, g %.1e, n_lap %.1e\n",
              GetParam(), samples, d.n, d.s, d.m, d.g, d.nL);
  EXPECT_GT(samples, 30);
  EXPECT_LT(d.n, 1.5e-3);
  EXPECT_LT(d.nL, 1.5e-3);
  EXPECT_LT(d.s, 3e-3);
  EXPECT_LT(d.m, 1e-3);
  EXPECT_LT(d.g, 3e-3);
}

INSTANTIATE_TEST_SUITE_P(Scenes, SolidShareNearBeds,
                         ::testing::Values("ogee45_H100", "ogee60_H100", "curvedBed_q1115", "hydrostatic", "damBreak"));
