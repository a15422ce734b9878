// MPS weight function, SPEC eq. (13) (Shakibaeinia & Jin 2010):
//   W(r, r_e) = (1 - r/r_e)^3  for 0 <= r < r_e,  0 otherwise.
// The lattice constants n0 (eq. 5 on a full lattice) and lambda (eq. 12) live in
// lattice_constants.hpp.
#pragma once

namespace wcmps {

[[nodiscard]] constexpr double kernelWeight(double r, double re) noexcept {
  if (r >= re || r < 0.0) return 0.0;
  const double s = 1.0 - r / re;
  return s * s * s;
}

}  // namespace wcmps
