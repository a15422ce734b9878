// Log-law wall function, method eq. (23):
//   u+ = (1/kappa) ln y+ + C+,   y+ = y u_tau / nu,   u+ = u / u_tau,
// kappa = 0.41, C+ configurable (5.2 by default; the seed prints 0.5, a typo for the
// smooth-wall 5.0-5.5). For a fluid particle next to a wall, u_tau is solved from the
// law for its tangential speed u and wall distance y, and the wall shear
// tau_w = rho u_tau^2 replaces the kernel viscous term with the wall. In the viscous
// sublayer (y+ below the crossing of u+ = y+ with the log law, 11.06 for C+ = 5.2)
// the linear law u+ = y+ is used instead.
#pragma once

namespace wcmps {

struct WallLawSettings {
  bool enabled = false;
  double kappa = 0.41;
  double cPlus = 5.2;
};

// y+ where u+ = y+ meets the log law.
[[nodiscard]] double sublayerCrossing(const WallLawSettings& s);

// u_tau for tangential speed u >= 0 at wall distance y > 0 (bracketed root of (23)).
[[nodiscard]] double frictionVelocity(double u, double y, double nu, const WallLawSettings& s);

}  // namespace wcmps
