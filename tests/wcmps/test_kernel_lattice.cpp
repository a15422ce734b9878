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
