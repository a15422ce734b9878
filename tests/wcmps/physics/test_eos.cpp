// EOS (20), free-surface criterion (22), SPS viscosity (3-4) and time-step bounds (21).
#include "wcmps/physics/eos.hpp"
#include "wcmps/physics/free_surface.hpp"
#include "wcmps/physics/sps.hpp"
#include "wcmps/time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace wcmps;

TEST(EquationOfState, TaitWithGammaSeven) {
  EquationOfState eos{1000.0, 20.0, 7.0, false};
  EXPECT_DOUBLE_EQ(eos.stiffness(), 1000.0 * 400.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(5.0, 5.0), 0.0);
  EXPECT_NEAR(eos.pressure(1.01, 1.0), eos.stiffness() * (std::pow(1.01, 7) - 1.0), 1e-9);
  EXPECT_LT(eos.pressure(0.99, 1.0), 0.0);
  eos.clampNegative = true;
  EXPECT_EQ(eos.pressure(0.99, 1.0), 0.0);
  // Linearised: p ~ rho c0^2 (n/n0 - 1) for small compression.
  EXPECT_NEAR(eos.pressure(1.0001, 1.0), 1000.0 * 400.0 * 1e-4, 0.01 * 1000.0 * 400.0 * 1e-4);
}

TEST(EquationOfState, TensionFloorLimitsThePressure) {
  EquationOfState eos;
  eos.c0 = 10.0;
  eos.clampNegative = false;
  eos.tensionFloor = 150.0;
  EXPECT_DOUBLE_EQ(eos.pressure(0.9, 1.0), -150.0);
  EXPECT_NEAR(eos.pressure(1.0 - 1e-6, 1.0), -eos.stiffness() * 7e-6, 1e-3);
  EXPECT_GT(eos.pressure(1.01, 1.0), 0.0);
  eos.clampNegative = true;
  EXPECT_EQ(eos.pressure(0.9, 1.0), 0.0);
}

TEST(FreeSurface, BetaThreshold) {
  EXPECT_TRUE(isFreeSurface(0.97, 1.0, 0.97));
  EXPECT_FALSE(isFreeSurface(0.971, 1.0, 0.97));
}

TEST(Sps, SmagorinskyOfSimpleShear) {
  // u = G y: S_xy = G/2, sqrt(2 S:S) = |G|.
  VelocityGradient g;
  g.dudy = 4.0;
  EXPECT_NEAR(smagorinskyViscosity(g, 0.18, 0.01), 0.0018 * 0.0018 * 4.0, 1e-15);
  EXPECT_EQ(smagorinskyViscosity(VelocityGradient{}, 0.18, 0.01), 0.0);
}

TEST(TimeStep, EachBoundWhenItIsTightest) {
  TimeStepSettings c = TimeStepSettings::paper();  // C = 0.2 on c0, viscous 0.125, acceleration 0.25
  c.maxDt = 1.0;
  const double dl = 0.01, c0 = 20.0;
  auto dt = chooseTimeStep(c, dl, c0, {2.0, 1e-6, 0.0});
  EXPECT_EQ(dt.bound, TimeStepBound::Courant);
  EXPECT_DOUBLE_EQ(dt.dt, 0.2 * dl / c0);  // (21): the flow speed does not enter
  dt = chooseTimeStep(c, dl, c0, {0.0, 1.0, 0.0});  // nu = 1 m^2/s: 1.25e-5 s < 1e-4 s
  EXPECT_EQ(dt.bound, TimeStepBound::Viscous);
  EXPECT_DOUBLE_EQ(dt.dt, 0.125 * dl * dl / 1.0);
  dt = chooseTimeStep(c, dl, c0, {0.0, 1e-6, 1e5});  // 0.25 sqrt(1e-7) = 7.9e-5 s
  EXPECT_EQ(dt.bound, TimeStepBound::Acceleration);
  EXPECT_DOUBLE_EQ(dt.dt, 0.25 * std::sqrt(dl / 1e5));
  c.maxDt = 1e-6;
  EXPECT_EQ(chooseTimeStep(c, dl, c0, {0.0, 1e-6, 0.0}).bound, TimeStepBound::Cap);
}

TEST(TimeStep, TheDefaultCourantBoundCountsTheFlowSpeed) {
  TimeStepSettings c;
  ASSERT_EQ(c.courantSpeed, CourantSpeed::SoundPlusFlow);
  const double dl = 0.01, c0 = 20.0;
  const TimeStep still = chooseTimeStep(c, dl, c0, {0.0, 1e-6, 0.0});
  const TimeStep moving = chooseTimeStep(c, dl, c0, {5.0, 1e-6, 0.0});
  EXPECT_EQ(moving.bound, TimeStepBound::Courant);
  EXPECT_DOUBLE_EQ(still.dt, c.courant * dl / c0);
  EXPECT_DOUBLE_EQ(moving.dt, c.courant * dl / (c0 + 5.0));
}
