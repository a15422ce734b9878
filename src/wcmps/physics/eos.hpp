// Equation of state of WC-MPS, SPEC eq. (20) (Shakibaeinia & Jin 2010):
//   p = k [ (n*/n0)^gamma - 1 ],  k = rho0 c0^2 / gamma,  gamma = 7.
// c0 is the artificial speed of sound, at least 10 x the largest flow speed so
// that density varies by less than 1 %.
#pragma once

#include <cmath>

namespace wcmps {

struct EquationOfState {
  double rho0 = 1000.0;  // kg/m^3
  double c0 = 10.0;      // m/s
  double gamma = 7.0;
  bool clampNegative = true;  // tension clipped to zero, the usual WC-MPS choice

  [[nodiscard]] double stiffness() const noexcept { return rho0 * c0 * c0 / gamma; }
  [[nodiscard]] double pressure(double n, double n0) const noexcept {
    const double p = stiffness() * (std::pow(n / n0, gamma) - 1.0);
    return (clampNegative && p < 0.0) ? 0.0 : p;
  }
};

}  // namespace wcmps
