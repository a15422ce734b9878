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

// The law of given settings. The sublayer crossing depends on kappa and C+ alone: it
// is solved once, here, not per particle and step.
class WallLaw {
 public:
  WallLaw() : WallLaw(WallLawSettings{}) {}
  WallLaw(const WallLawSettings& settings);  // NOLINT(google-explicit-constructor): settings are the law

  [[nodiscard]] const WallLawSettings& settings() const noexcept { return settings_; }
  [[nodiscard]] bool enabled() const noexcept { return settings_.enabled; }
  // y+ where u+ = y+ meets the log law.
  [[nodiscard]] double sublayerCrossing() const noexcept { return crossing_; }
  // u_tau for tangential speed u >= 0 at wall distance y > 0 (bracketed root of (23)).
  [[nodiscard]] double frictionVelocity(double u, double y, double nu) const;

 private:
  WallLawSettings settings_;
  double crossing_;
};

}  // namespace wcmps
