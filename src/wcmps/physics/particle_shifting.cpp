#include "wcmps/physics/particle_shifting.hpp"

#include "wcmps/kernel.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

void shiftParticles(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const ShiftingSettings& settings, double dt, Scratch& scratch) {
  const auto count = static_cast<long>(list.count());
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double diffusion = settings.coefficient * 0.5 * re * settings.speed * dt;  // A h U dt
  const double cap = 0.1 * k.spacing;
  const double scale = diffusion / k.density.n0;
  const bool correctVelocity = settings.correctVelocity;
  for (auto* a : {&scratch.shiftX, &scratch.shiftY, &scratch.shiftU, &scratch.shiftV}) a->resize(ps.size());
  // Shifts first, from the positions as they are; then all particles move at once.
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    scratch.shiftX[i] = scratch.shiftY[i] = 0.0;
    scratch.shiftU[i] = scratch.shiftV[i] = 0.0;
    if (!ps.isFluid(i)) continue;
    // One pass over the neighbours: grad C, and for the velocity correction the
    // renormalised grad u = M^-1 sum w (u_j - u_i) r_ij / r^2, M = sum w r_ij r_ij / r^2,
    // over fluid neighbours (exact for a linear field next to a wall or the surface).
    double gx = 0.0, gy = 0.0;
    double mxx = 0.0, mxy = 0.0, myy = 0.0, gux = 0.0, guy = 0.0, gvx = 0.0, gvy = 0.0;
    bool nearSurface = ps.surface[i] != 0;
    list.forEachWithin(ps, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
      const Kind kj = ps.kind[j];
      if (kj == Kind::Storage || r2 <= 0.0) return;
      const double r = std::sqrt(r2), s = 1.0 - r * inverseRe;
      // W'(r) (r_i - r_j)/r with W' = -3 s^2 / r_e and (dx, dy) = r_j - r_i.
      const double f = 3.0 * s * s * inverseRe / r * k.weightOf(kj);
      gx += f * dx;
      gy += f * dy;
      if (kj != Kind::Fluid) return;
      if (ps.surface[j]) nearSurface = true;
      if (!correctVelocity) return;
      const double w = s * s * s / r2;  // kernelWeightInside(r2, 1/r_e) / r^2
      mxx += w * dx * dx;
      mxy += w * dx * dy;
      myy += w * dy * dy;
      const double du = ps.u[j] - ps.u[i], dv = ps.v[j] - ps.v[i];
      gux += w * du * dx;
      guy += w * du * dy;
      gvx += w * dv * dx;
      gvy += w * dv * dy;
    });
    double sx = -scale * gx, sy = -scale * gy;
    if (nearSurface) {
      const double g = std::hypot(gx, gy);
      if (g > 0.0) {
        const double nx = -gx / g, ny = -gy / g;  // outward normal
        const double along = sx * nx + sy * ny;
        sx -= along * nx;
        sy -= along * ny;
      }
    }
    const double size = std::hypot(sx, sy);
    if (size > cap) {
      sx *= cap / size;
      sy *= cap / size;
    }
    scratch.shiftX[i] = sx;
    scratch.shiftY[i] = sy;
    // The velocity carried to the new position, u(r + dr) = u + (dr . grad) u: without it,
    // shifting across a shear layer mixes the layers' velocities.
    const double det = mxx * myy - mxy * mxy;
    if (correctVelocity && det > 1e-6 * (mxx + myy) * (mxx + myy)) {
      // grad u = M^-1 b for each component (M symmetric).
      const double ux = (myy * gux - mxy * guy) / det, uy = (mxx * guy - mxy * gux) / det;
      const double vx = (myy * gvx - mxy * gvy) / det, vy = (mxx * gvy - mxy * gvx) / det;
      scratch.shiftU[i] = sx * ux + sy * uy;
      scratch.shiftV[i] = sx * vx + sy * vy;
    }
  }
  const double rho0 = settings.pressureDensity;
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    if (rho0 > 0.0) ps.p[i] -= rho0 * (scratch.shiftX[i] * ps.apx[i] + scratch.shiftY[i] * ps.apy[i]);
    ps.x[i] += scratch.shiftX[i];
    ps.y[i] += scratch.shiftY[i];
    ps.u[i] += scratch.shiftU[i];
    ps.v[i] += scratch.shiftV[i];
  }
}

}  // namespace wcmps
