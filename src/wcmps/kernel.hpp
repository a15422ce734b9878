// MPS weight function, method eq. (13) (Shakibaeinia & Jin 2010):
//   W(r, r_e) = (1 - r/r_e)^3  for 0 <= r < r_e,  0 otherwise.
// The lattice constants n0 (eq. 5 on a full lattice) and lambda (eq. 12) live in
// lattice_constants.hpp.
#pragma once

#include <cmath>

namespace wcmps {

[[nodiscard]] constexpr double kernelWeight(double r, double re) noexcept {
  if (r >= re || r < 0.0) return 0.0;
  const double s = 1.0 - r / re;
  return s * s * s;
}

// The same weight for a pair already known to lie inside r_e, from r^2 and 1/r_e:
// the sweeps' form (no branch, no division; equal to kernelWeight to round-off).
[[nodiscard]] inline double kernelWeightInside(double r2, double inverseRe) noexcept {
  const double s = 1.0 - std::sqrt(r2) * inverseRe;
  return s * s * s;
}

// -dW/dr for a pair inside r_e: 3 (1 - r/r_e)^2 / r_e (the conservative gradient's weight,
// physics/pressure_term.hpp).
[[nodiscard]] inline double kernelSlopeInside(double r, double inverseRe) noexcept {
  const double s = 1.0 - r * inverseRe;
  return 3.0 * s * s * inverseRe;
}

// -W'(r) / r for a pair inside r_e, from r^2: the conservative gradient's pair weight, and
// that of its adjoint divergence (physics/pressure_evolution.hpp).
[[nodiscard]] inline double kernelSlopeOverDistance(double r2, double inverseRe) noexcept {
  const double r = std::sqrt(r2);
  return kernelSlopeInside(r, inverseRe) / r;
}

}  // namespace wcmps
