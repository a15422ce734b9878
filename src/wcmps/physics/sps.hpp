// Sub-particle-scale turbulence (Gotoh et al. 2001), Smagorinsky closure,
// method eqs. (3)-(4):
//   nu_t = (C_s Delta)^2 sqrt(2 S_ij S_ij),  S_ij = (du_i/dx_j + du_j/dx_i) / 2,
// with Delta the particle spacing and the velocity gradient from eq. (9).
#pragma once

#include <cmath>

namespace wcmps {

struct VelocityGradient {
  double dudx = 0.0, dudy = 0.0, dvdx = 0.0, dvdy = 0.0;
};

[[nodiscard]] inline double smagorinskyViscosity(const VelocityGradient& g, double cs, double delta) noexcept {
  const double sxx = g.dudx, syy = g.dvdy, sxy = 0.5 * (g.dudy + g.dvdx);
  const double sijSij = sxx * sxx + syy * syy + 2.0 * sxy * sxy;
  const double length = cs * delta;
  return length * length * std::sqrt(2.0 * sijSij);
}

}  // namespace wcmps
