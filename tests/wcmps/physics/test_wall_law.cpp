// The log-law wall function (23): the friction velocity solves the law it was
// asked for, the viscous sublayer takes over below the crossing, the two meet there.
#include "wcmps/physics/wall_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wcmps;

TEST(WallLaw, FrictionVelocitySatisfiesTheLogLaw) {
  const WallLaw s(WallLawSettings{true, 0.41, 5.2});
  const double nu = 1.0e-6;
  for (double u : {0.1, 0.5, 2.0})
    for (double y : {0.0025, 0.005, 0.02}) {
      const double uTau = s.frictionVelocity(u, y, nu);
      const double yPlus = y * uTau / nu;
      ASSERT_GT(yPlus, s.sublayerCrossing());
      EXPECT_NEAR(u / uTau, std::log(yPlus) / s.settings().kappa + s.settings().cPlus, 1e-9) << "u " << u << " y " << y;
    }
}

TEST(WallLaw, ViscousSublayerBelowTheCrossing) {
  const WallLaw s(WallLawSettings{true, 0.41, 5.2});
  EXPECT_NEAR(s.sublayerCrossing(), 11.06, 0.01);  // the classical value for C+ = 5.2
  const double nu = 1.0e-6, y = 1.0e-4, u = 0.01;  // y+ about 3
  const double uTau = s.frictionVelocity(u, y, nu);
  EXPECT_NEAR(u / uTau, y * uTau / nu, 1e-12);  // u+ = y+
  EXPECT_EQ(s.frictionVelocity(0.0, y, nu), 0.0);
}

TEST(WallLaw, ContinuousAcrossTheCrossing) {
  const WallLaw s(WallLawSettings{true, 0.41, 5.2});
  const double nu = 1.0e-6, y = 0.001, yc = s.sublayerCrossing();
  // u for which the linear law puts the particle exactly at the crossing: u+ = y+ = yc.
  const double uTauC = yc * nu / y, uC = yc * uTauC;
  EXPECT_NEAR(s.frictionVelocity(uC * (1.0 - 1e-9), y, nu), uTauC, 1e-9 * uTauC + 1e-12);
  EXPECT_NEAR(s.frictionVelocity(uC * (1.0 + 1e-9), y, nu), uTauC, 1e-6 * uTauC);
}
