// The pressure sweep (physics/pressure_term.hpp) against the plain operators of
// operators.hpp, its reference: the pressure acceleration against -(1/rho0) <grad p> (9)
// on a jittered lattice in open water and next to a wall with dummy layers, the
// symmetric and minimum forms by their reference pressure, the normal-only wall force,
// and a subdivided wall's share of the number density.
#include "wcmps/kernel.hpp"
#include "wcmps/lattice_constants.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/pressure_term.hpp"
#include "particle_block.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace wcmps;

namespace {
using test::kDl;
using test::makeScene;
using test::relativeDifference;
using test::Scene;
}  // namespace

TEST(PressureTerm, PressureAccelerationIsTheGradientOperator) {
  for (const bool withWall : {false, true}) {
    Scene s = makeScene(16, 12, 0.2, withWall);
    const double rho0 = 1000.0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.kind[i] == Kind::Dummy ? 0.0 : 500.0 + 3.0e4 * s.ps.x[i] - 9810.0 * s.ps.y[i] + 1.0e5 * s.ps.x[i] * s.ps.y[i];
    pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = PressureGradientForm::Difference}, s.scratch);
    int checked = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      // Dummy particles carry no pressure: the reference leaves them out too.
      const Vec2 g = gradient(s.ps, s.grid, i, s.ps.p.data(), s.k.reDensity, s.k.density.n0, Neighbours::NoDummy);
      EXPECT_LT(relativeDifference(Vec2(s.scratch.px[i], s.scratch.py[i]), -g / rho0), 1e-12) << "particle " << i;
      ++checked;
    }
    EXPECT_EQ(checked, 16 * 12);
  }
}

TEST(PressureTerm, SymmetricAndMinimumFormsDifferFromTheGradientByTheirReference) {
  // sum (p_j - pRef) e_ij = sum (p_j - p_i) e_ij + (p_i - pRef) sum e_ij, with
  // pRef = -p_i (symmetric) or min(p_i, min_j p_j) (minimum); (d/n0) sum e_ij is the
  // gradient operator applied to a field that is 1 at every neighbour and 0 at i.
  Scene s = makeScene(14, 10, 0.25, true);
  const double rho0 = 1000.0;
  for (std::size_t i = 0; i < s.ps.size(); ++i) s.ps.p[i] = s.ps.kind[i] == Kind::Dummy ? 0.0 : 2000.0 - 9810.0 * s.ps.y[i] + 50.0 * std::sin(300.0 * s.ps.x[i]);
  for (const auto form : {PressureGradientForm::Symmetric, PressureGradientForm::Minimum}) {
    pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = form}, s.scratch);
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      if (!s.ps.isFluid(i)) continue;
      double pMin = s.ps.p[i];
      std::vector<double> indicator(s.ps.size(), 1.0);
      indicator[i] = 0.0;
      s.grid.forEachNeighbour(s.ps, i, s.ps.x[i], s.ps.y[i], s.k.reDensity, [&](std::size_t j, double, double, double) {
        if (s.ps.kind[j] != Kind::Dummy) pMin = std::min(pMin, s.ps.p[j]);
      });
      const double pRef = form == PressureGradientForm::Symmetric ? -s.ps.p[i] : pMin;
      const Vec2 sumE = gradient(s.ps, s.grid, i, indicator.data(), s.k.reDensity, s.k.density.n0, Neighbours::NoDummy);
      const Vec2 g = gradient(s.ps, s.grid, i, s.ps.p.data(), s.k.reDensity, s.k.density.n0, Neighbours::NoDummy);
      const Vec2 expected = -(g + (s.ps.p[i] - pRef) * sumE) / rho0;
      EXPECT_LT(relativeDifference(Vec2(s.scratch.px[i], s.scratch.py[i]), expected), 1e-10) << "particle " << i;
    }
  }
}

TEST(PressureTerm, NormalOnlyWallForceHasNoTangentialPart) {
  // One fluid particle over a flat wall, at tangential offsets between two wall
  // particles, with the fluid's pressure gradient switched off (only the particle and
  // the wall): the pairwise wall force has a tangential part that changes sign with
  // the offset (a washboard that brakes a sliding row), the normal-only one none, and
  // the two agree on the normal part.
  for (const double offset : {0.1, 0.25, 0.4}) {
    Particles ps;
    ps.add(Kind::Fluid, Vec2(offset * kDl, 0.5 * kDl));
    for (int layer = 0; layer <= 3; ++layer)
      for (int i = -5; i <= 5; ++i) {
        ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, Vec2(i * kDl, -(layer + 0.5) * kDl));
        if (layer == 0) ps.nx.back() = 0.0f, ps.ny.back() = 1.0f;
      }
    OperatorConstants k;
    k.spacing = kDl;
    k.reDensity = 2.1 * kDl;
    k.reLaplacian = 3.1 * kDl;
    k.density = latticeConstants(kDl, k.reDensity);
    k.laplacian = latticeConstants(kDl, k.reLaplacian);
    NeighbourGrid grid(Box{Vec2(-0.1, -0.1), Vec2(0.1, 0.1)}, k.reLaplacian + kDl);
    grid.update(ps);
    NeighbourList list;
    list.build(ps, grid, k.reLaplacian + kDl);
    Scratch scratch;
    scratch.resize(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) ps.p[i] = 1000.0;
    std::size_t fluid = 0;
    while (!ps.isFluid(fluid)) ++fluid;
    pressureAcceleration(ps, list, k, 1000.0, PressureSettings{.form = PressureGradientForm::Symmetric}, scratch);
    const Vec2 pairwise(scratch.px[fluid], scratch.py[fluid]);
    pressureAcceleration(ps, list, k, 1000.0, PressureSettings{.form = PressureGradientForm::Symmetric, .wallNormalOnly = true}, scratch);
    const Vec2 normal(scratch.px[fluid], scratch.py[fluid]);
    EXPECT_GT(std::abs(pairwise.x()), 1e-3 * pairwise.y()) << "offset " << offset;
    EXPECT_EQ(normal.x(), 0.0) << "offset " << offset;
    EXPECT_NEAR(normal.y(), pairwise.y(), 1e-12 * pairwise.y()) << "offset " << offset;
    EXPECT_GT(normal.y(), 0.0);  // pushed off the wall
  }
}

TEST(PressureTerm, SubdividedWallFillsTheKernelAsTheLatticeDoes) {
  // A fluid particle dl/2 above a flat wall line, wall layers at (k + 1/2) dl below it:
  // with 2 or 4 wall particles per spacing, each weighing 1/subdivision, the wall's
  // share of n is the one-per-spacing wall's averaged over where the particle sits
  // along it (within 1 %), and it no longer swings with that position.
  auto wallShare = [](int subdivision, double offset) {
    Particles ps;
    ps.add(Kind::Fluid, Vec2(offset * kDl, 0.5 * kDl));
    for (int layer = 0; layer <= 3; ++layer)
      for (int i = -6 * subdivision; i <= 6 * subdivision; ++i)
        ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, Vec2((i + 0.5) * kDl / subdivision, -(layer + 0.5) * kDl));
    OperatorConstants k;
    k.spacing = kDl;
    k.reDensity = 2.1 * kDl;
    k.density = latticeConstants(kDl, k.reDensity);
    k.solidWeight = 1.0 / subdivision;
    double n = 0.0;
    for (std::size_t j = 1; j < ps.size(); ++j)
      n += kernelWeight((ps.position(j) - ps.position(0)).norm(), k.reDensity) * k.weightOf(ps.kind[j]);
    return n / k.density.n0;
  };
  double mean1 = 0.0, min1 = 1e9, max1 = -1e9;
  for (int m = 0; m < 20; ++m) {
    const double s = wallShare(1, m / 20.0);
    mean1 += s / 20.0, min1 = std::min(min1, s), max1 = std::max(max1, s);
  }
  for (const int subdivision : {2, 4}) {
    double min = 1e9, max = -1e9;
    for (int m = 0; m < 20; ++m) {
      const double s = wallShare(subdivision, m / 20.0);
      EXPECT_NEAR(s / mean1, 1.0, 0.01) << "subdivision " << subdivision << " offset " << m / 20.0;
      min = std::min(min, s), max = std::max(max, s);
    }
    EXPECT_LT(max - min, 0.5 * (max1 - min1)) << "subdivision " << subdivision;
  }
}

TEST(PressureTerm, ArtificialPressurePushesAParticleUnderTensionBackFromItsNeighbour) {
  // Monaghan 2000: under uniform tension the pair sum pulls a particle displaced towards a
  // neighbour on towards it (the tensile instability); (R_i + R_j) f^4, R = epsilon |p|,
  // pushes it back. On the undisturbed lattice the correction cancels by symmetry. With
  // epsilon = 0.5 it restores at every displacement up to 0.8 dl for the MPS weight over
  // 2.1 dl and the Wendland weight over 3.5 dl (0.2, Monaghan's value for kernels about a
  // spacing wide, restores the first, and the second by about as much as the pair sum
  // pulls: neutral).
  for (const auto& [shape, re] : {std::pair{KernelShape::Mps, 2.1}, std::pair{KernelShape::Wendland, 3.5}})
    for (const auto form : {PressureGradientForm::Symmetric, PressureGradientForm::Conservative}) {
      SCOPED_TRACE(re);
      Scene s = makeScene(14, 14, 0.0, false);
      s.k.shape = shape;
      s.k.reDensity = re * kDl;
      s.k.density = latticeConstants(kDl, s.k.reDensity, shape);
      const double rho0 = 1000.0;
      std::size_t centre = s.ps.size();
      for (std::size_t i = 0; i < s.ps.size(); ++i)
        if ((s.ps.position(i) - Vec2(6.0 * kDl, 6.0 * kDl)).norm() < 0.1 * kDl) centre = i;
      ASSERT_LT(centre, s.ps.size()) << "no particle at the lattice's centre";
      std::fill(s.ps.p.begin(), s.ps.p.end(), -1000.0);
      auto acceleration = [&](double epsilon) {
        pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.form = form, .tensileCorrection = epsilon}, s.scratch);
        return Vec2(s.scratch.px[centre], s.scratch.py[centre]);
      };
      EXPECT_LT(acceleration(0.5).norm(), 1e-9);
      const double x0 = s.ps.x[centre];
      for (const double towards : {0.1, 0.2, 0.4, 0.6, 0.8}) {  // towards the neighbour at +dl
        s.ps.x[centre] = x0 + towards * kDl;
        const Vec2 plain = acceleration(0.0), corrected = acceleration(0.5);
        EXPECT_GT(plain.x(), 0.0) << towards << " dl: the pair sum under tension should pull towards the neighbour";
        EXPECT_LT(corrected.x(), 0.0) << towards << " dl: the artificial pressure should push back";
        EXPECT_NEAR(corrected.y(), 0.0, 1e-9);
      }
    }
}

// Compressed volumes (`[mps] particle_volume = "compressed"`, pressure_term.hpp): a column of
// still water compressed by its own weight (c0 = 10 m/s, so that the bottom rows are 2.5 %
// closer than dl), its rows spaced dl / (1 + p / rho0 c0^2) as a tank's fixed width makes
// them, its pressure rho g over the compressed depth. Held up by exactly g (-grad p / rho)
// with the particles' own volumes; with every particle at V0 it reads the gradient high by
// about four times the packing p / rho0 c0^2 (so the pressure that holds a real column up
// settles below its weight).
TEST(PressureTerm, CompressedVolumesHoldUpAColumnCompressedByItsWeight) {
  const double rho0 = 1000.0, g = 9.81, compressibility = 1.0e-5;  // 1 / (rho0 c0^2)
  const int columns = 24, rows = 30;
  Scene s = makeScene(columns, rows, 0.0, false);
  // Top row first: each row below dl / (1 + p / K) lower, at the mean pressure between them.
  std::vector<double> rowY(rows), rowP(rows);
  rowY[0] = rows * kDl;
  rowP[0] = rho0 * g * 0.5 * kDl;
  for (int k = 1; k < rows; ++k) {
    double p = rowP[k - 1], dy = kDl;
    for (int iteration = 0; iteration < 20; ++iteration) {
      dy = kDl / (1.0 + 0.5 * (rowP[k - 1] + p) * compressibility);
      p = rowP[k - 1] + rho0 * (1.0 + 0.5 * (rowP[k - 1] + p) * compressibility) * g * dy;
    }
    rowY[k] = rowY[k - 1] - dy;
    rowP[k] = p;
  }
  for (std::size_t i = 0; i < s.ps.size(); ++i) {
    const int k = rows - 1 - static_cast<int>(std::lround(s.ps.y[i] / kDl));
    s.ps.y[i] = rowY[static_cast<std::size_t>(k)];
    s.ps.p[i] = rowP[static_cast<std::size_t>(k)];
  }
  s.k.shape = KernelShape::Wendland;
  s.k.reDensity = 3.5 * kDl;
  s.k.density = latticeConstants(kDl, s.k.reDensity, KernelShape::Wendland);
  s.grid.update(s.ps);  // may reorder the particles
  s.list.build(s.ps, s.grid, s.k.reDensity + kDl);
  for (const double volumes : {0.0, compressibility}) {
    pressureAcceleration(s.ps, s.list, s.k, rho0, PressureSettings{.volumeCompressibility = volumes}, s.scratch);
    double error = 0.0, packing = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < s.ps.size(); ++i) {
      const double x = s.ps.x[i] / kDl;
      int k = 0;  // the row: the nearest row height
      for (int r = 1; r < rows; ++r)
        if (std::abs(rowY[static_cast<std::size_t>(r)] - s.ps.y[i]) < std::abs(rowY[static_cast<std::size_t>(k)] - s.ps.y[i])) k = r;
      if (x < 4 || x > columns - 5 || k < 4 || k > rows - 5) continue;  // full kernel
      error += s.scratch.py[i] / g - 1.0;
      packing += s.ps.p[i] * compressibility;
      ++count;
    }
    ASSERT_GT(count, 100);
    error /= count, packing /= count;
    if (volumes > 0.0) {
      EXPECT_LT(std::abs(error), 0.15 * packing) << "held up by g (1 + error) with the particles' volumes";
    } else {
      // Measured 4.1 times the packing (4.0 at c0 = 31.6 m/s): once from dividing by rho0
      // rather than rho, the rest from summing at V0 over rows packed closer, and closer
      // with depth.
      EXPECT_GT(error, 3.0 * packing) << "held up by g (1 + error) with every particle at V0";
    }
  }
}
