// Kernel (13), n0 (5) and lambda (12) on a full 2D lattice, against sums written
// out independently here from the neighbour shells of the square lattice.
#include "wcmps/kernel.hpp"
#include "wcmps/lattice_constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

using wcmps::kernelWeight;

TEST(Kernel, ThirdOrderPolynomial) {
  EXPECT_DOUBLE_EQ(kernelWeight(0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(kernelWeight(1.0, 2.0), 0.125);
  EXPECT_DOUBLE_EQ(kernelWeight(1.5, 2.0), 0.25 * 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(kernelWeight(2.0, 2.0), 0.0);  // zero at and beyond r_e
  EXPECT_DOUBLE_EQ(kernelWeight(3.0, 2.0), 0.0);
}

// The shells of a square lattice within 2.1 dl: 4 at dl, 4 at sqrt(2) dl, 4 at 2 dl.
TEST(LatticeConstants, NumberDensityRadius) {
  const double dl = 0.01, re = 2.1 * dl;
  const double w1 = std::pow(1.0 - 1.0 / 2.1, 3), w2 = std::pow(1.0 - std::sqrt(2.0) / 2.1, 3),
               w3 = std::pow(1.0 - 2.0 / 2.1, 3);
  const double n0 = 4.0 * (w1 + w2 + w3);
  const double lambda = 4.0 * dl * dl * (w1 + 2.0 * w2 + 4.0 * w3) / n0;
  const auto k = wcmps::latticeConstants(dl, re);
  EXPECT_NEAR(k.n0, n0, 1e-14);
  EXPECT_NEAR(k.n0, 0.714622, 1e-6);
  EXPECT_NEAR(k.lambda, lambda, 1e-18);
}

// Within 3.1 dl the shells are r^2 = 1, 2, 4, 5, 8, 9 (dl^2), with 4, 4, 4, 8, 4, 4 members.
TEST(LatticeConstants, LaplacianRadius) {
  const double dl = 0.02, re = 3.1 * dl;
  const int shells[][2] = {{1, 4}, {2, 4}, {4, 4}, {5, 8}, {8, 4}, {9, 4}};
  double n0 = 0.0, r2w = 0.0;
  for (const auto& s : shells) {
    const double w = std::pow(1.0 - std::sqrt(static_cast<double>(s[0])) / 3.1, 3);
    n0 += s[1] * w;
    r2w += s[1] * w * s[0] * dl * dl;
  }
  const auto k = wcmps::latticeConstants(dl, re);
  EXPECT_NEAR(k.n0, n0, 1e-13);
  EXPECT_NEAR(k.lambda, r2w / n0, 1e-16);
  EXPECT_NEAR(k.lambda / (dl * dl), 1.84408, 1e-5);
}

// The Wendland C2 weight (kernel.hpp): its values, its slope against a central difference
// of the weight, and the sweeps' forms (from r^2 and 1/r_e) equal to the plain ones.
TEST(Kernel, WendlandValuesAndSlope) {
  using wcmps::WendlandWeight;
  const double re = 0.035, inverse = 1.0 / re;
  EXPECT_DOUBLE_EQ(WendlandWeight::at(0.0, re), 1.0);
  EXPECT_DOUBLE_EQ(WendlandWeight::at(0.5 * re, re), std::pow(0.5, 4) * 3.0);
  EXPECT_DOUBLE_EQ(WendlandWeight::at(re, re), 0.0);
  EXPECT_DOUBLE_EQ(WendlandWeight::at(2.0 * re, re), 0.0);
  for (const double q : {0.05, 0.2, 0.4, 0.6, 0.8, 0.95}) {
    const double r = q * re, h = 1e-7 * re;
    const double numeric = -(WendlandWeight::at(r + h, re) - WendlandWeight::at(r - h, re)) / (2.0 * h);
    EXPECT_NEAR(WendlandWeight::slope(r, inverse), numeric, 1e-6 * std::abs(numeric)) << "q = " << q;
    EXPECT_NEAR(WendlandWeight::inside(r * r, inverse), WendlandWeight::at(r, re), 1e-15);
    EXPECT_NEAR(WendlandWeight::slopeOverDistance(r * r, inverse), WendlandWeight::slope(r, inverse) / r,
                1e-12 * WendlandWeight::slope(r, inverse) / r);
  }
  // Smooth at r = 0, where the MPS weight's -W'/r diverges: the reason for the second weight.
  EXPECT_NEAR(WendlandWeight::slopeOverDistance(0.0, inverse), 20.0 * inverse * inverse, 1e-9);
}

// The MPS weight through the shape-generic names is the one the sweeps have always used.
TEST(Kernel, MpsWeightUnderBothNames) {
  for (const double r : {0.0, 0.3, 1.0, 1.9, 2.1, 3.0}) {
    EXPECT_DOUBLE_EQ(wcmps::kernelWeight(wcmps::KernelShape::Mps, r, 2.1), kernelWeight(r, 2.1));
    if (r > 0.0 && r < 2.1) {
      EXPECT_DOUBLE_EQ(wcmps::kernelSlope(wcmps::KernelShape::Mps, r, 2.1), wcmps::kernelSlopeInside(r, 1.0 / 2.1));
    }
  }
}

// Wendland lattice constants against sums written out here, at the radius the generalized
// walls run with; and the continuum relation sum(-W' r) = d (n0 + W(0)) (integration by
// parts; the lattice's n0 leaves the particle itself out), which sets the pressure the slope
// divergence gives a change of n (physics/pressure_evolution.hpp), within 1 % on the lattice.
TEST(LatticeConstants, WendlandRadius) {
  const double dl = 0.005, re = 3.5 * dl;
  double n0 = 0.0, r2w = 0.0, slope = 0.0;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b) {
      if (a == 0 && b == 0) continue;
      const double q = std::hypot(a, b) / 3.5;
      if (q >= 1.0) continue;
      const double w = std::pow(1.0 - q, 4) * (1.0 + 4.0 * q);
      n0 += w;
      r2w += w * (a * a + b * b) * dl * dl;
      slope += 20.0 * q * q * std::pow(1.0 - q, 3);  // -W'(r) r = 20 q^2 (1 - q)^3
    }
  const auto k = wcmps::latticeConstants(dl, re, wcmps::KernelShape::Wendland);
  EXPECT_NEAR(k.n0, n0, 1e-12);
  EXPECT_NEAR(k.lambda, r2w / n0, 1e-16);
  EXPECT_NEAR(k.slope, slope, 1e-11);
  EXPECT_NEAR(k.slope / (2.0 * (k.n0 + 1.0)), 1.0, 0.01);
}
