// Equation of state of WC-MPS, method eq. (20) (Shakibaeinia & Jin 2010):
//   p = k [ (n*/n0)^gamma - 1 ],  k = rho0 c0^2 / gamma,  gamma = 7.
// c0 is the artificial speed of sound, at least 10 x the largest flow speed so
// that density varies by less than 1 %.
#pragma once

#include <algorithm>
#include <cmath>

namespace wcmps {

struct EquationOfState {
  double rho0 = 1000.0;  // kg/m^3
  double c0 = 0.0;       // m/s; no default: a case gives it (eos.c0, or eos.u_max times eos.ratio)
  double gamma = 7.0;
  bool clampNegative = true;  // tension clipped to zero, the usual WC-MPS choice
  double tensionFloor = 0.0;  // Pa, > 0: tension (when kept) limited to -tensionFloor

  [[nodiscard]] double stiffness() const noexcept { return rho0 * c0 * c0 / gamma; }
  [[nodiscard]] double pressure(double n, double n0) const noexcept {
    const double ratio = n / n0;
    // gamma = 7 (the default) by multiplication: pow() was 4 % of the step.
    const double power = gamma == 7.0 ? seventh(ratio) : std::pow(ratio, gamma);
    return limitTension(stiffness() * (power - 1.0));
  }
  // p with the tension rule applied: clipped to zero, floored, or kept.
  [[nodiscard]] double limitTension(double p) const noexcept {
    if (p >= 0.0) return p;
    if (clampNegative) return 0.0;
    return tensionFloor > 0.0 ? std::max(p, -tensionFloor) : p;
  }

 private:
  [[nodiscard]] static double seventh(double x) noexcept {
    const double x2 = x * x, x4 = x2 * x2;
    return x4 * x2 * x;
  }
};

}  // namespace wcmps
