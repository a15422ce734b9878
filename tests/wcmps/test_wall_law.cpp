// The log-law wall function (23): the friction velocity solves the law it was
// asked for, the viscous sublayer takes over below the crossing, the two meet there.
#include "wcmps/physics/wall_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wcmps;

TEST(WallLaw, FrictionVelocitySatisfiesTheLogLaw) {
  const WallLawSettings s{true, 0.41, 5.2};
  const double nu = 1.0e-6;
  for (double u : {0.1, 0.5, 2.0})
    for (double y : {0.0025, 0.005, 0.02}) {
      const double uTau = frictionVelocity(u, y, nu, s);
      const double yPlus = y * uTau / nu;
      ASSERT_GT(yPlus, sublayerCrossing(s));
      EXPECT_NEAR(u / uTau, std::log(yPlus) / s.kappa + s.cPlus, 1e-9) << "u " << u << " y " << y;
    }
}

TEST(WallLaw, ViscousSublayerBelowTheCrossing) {
  const WallLawSettings s{true, 0.41, 5.2};
  EXPECT_NEAR(sublayerCrossing(s), 11.06, 0.01);  // the classical value for C+ = 5.2
  const double nu = 1.0e-6, y = 1.0e-4, u = 0.01;  // y+ about 3
  const double uTau = frictionVelocity(u, y, nu, s);
  EXPECT_NEAR(u / uTau, y * uTau / nu, 1e-12);  // u+ = y+
  EXPECT_EQ(frictionVelocity(0.0, y, nu, s), 0.0);
}

TEST(WallLaw, ContinuousAcrossTheCrossing) {
  const WallLawSettings s{true, 0.41, 5.2};
  const double nu = 1.0e-6, y = 0.001, yc = sublayerCrossing(s);
  // u for which the linear law puts the particle exactly at the crossing: u+ = y+ = yc.
  const double uTauC = yc * nu / y, uC = yc * uTauC;
  EXPECT_NEAR(frictionVelocity(uC * (1.0 - 1e-9), y, nu, s), uTauC, 1e-9 * uTauC + 1e-12);
  EXPECT_NEAR(frictionVelocity(uC * (1.0 + 1e-9), y, nu, s), uTauC, 1e-6 * uTauC);
}
