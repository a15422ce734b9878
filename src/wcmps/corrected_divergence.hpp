// The velocity divergence through the corrective matrix beside the free surface
// (`[mps] divergence_correction`, physics/pressure_evolution.hpp; [project] beyond the paper).
// The continuity pressure's divergence (d / S) sum_j e_ij (u_j - u_i).r_ij is exact for a
// linear velocity only where the kernel is full, sum_j e_ij r_ij r_ij^T = (S / d) I. Where the
// surface cuts the kernel into a strip (a sheet a few spacings deep under a kernel of 3.5 dl)
// the strip's moments are anisotropic, M_xx >> M_yy, and a sheet that speeds up and thins
// (du/dx = -dv/dy > 0, no divergence) reads (d / S)(M_xx - M_yy) du/dx > 0: its pressure falls
// below the atmosphere's and sucks more water over a crest than the head carries.
// Fitted through the moments, grad u = G M^-1 with G = sum_j e_ij (u_j - u_i) r_ij^T reads a
// linear field exactly on any support with two independent directions. Three choices keep the
// fit as stable as the kernel sum it replaces:
// - its strength: tr(G M^-1) is scaled by tr M / tr M_full, so that an isotropic cut support (a
//   flat surface's half kernel) keeps the kernel sum's own response and only the anisotropy is
//   corrected; the stiffest direction is then never stiffer than the full kernel's, which the
//   time step is set for (without it the chutes' sheets blew up within 0.2 s);
// - the walls: in the fit they move relative to the particle at -(u.s^) s^, s = sum_walls e r,
//   a free-slip wall along its own mean direction. A wall at rest (du = -u) reads the shear of
//   every particle sliding along it as divergence wherever M is tilted, and each wall
//   particle's own normal reads a convex bed's curvature as suction: both pulled particles
//   through the chutes' walls;
// - M's eigenvalues are held at or above kMinimumMomentFraction of the full kernel's, so that a
//   particle whose neighbours lie nearly on a line does not divide by almost nothing (a floor of
//   0.5 ran fewer scenes to their end than 0.25: docs/validation/divergence-correction.md).
// The pressure term's pair is then (A_i p_i + A_j p_j) e r, A the scaled inverse (S / d) x
// tr-strength x M^-1 (physics/pressure_term.hpp): the corrected divergence's adjoint, so that
// an inviscid block keeps its energy as with the kernel sums
// (tests/wcmps/physics/test_pressure_evolution.cpp).
#pragma once

#include <algorithm>
#include <cmath>

namespace wcmps {

// The least eigenvalue of (d / S) M kept (the full kernel's is 1): M^-1 amplifies a
// difference by at most its inverse.
inline constexpr double kMinimumMomentFraction = 0.25;

// The sums of one particle: G = sum e du r^T (gxy = sum e du_x r_y, ...), M = sum e r r^T.
struct DivergenceMoments {
  double gxx = 0.0, gxy = 0.0, gyx = 0.0, gyy = 0.0;
  double mxx = 0.0, mxy = 0.0, myy = 0.0;
  double sx = 0.0, sy = 0.0;  // the walls' sum e r, closed by closeWalls
};

// One neighbour's share of i's sums: weight e, du = u_j - u_i, r = r_j - r_i. A wall or dummy
// neighbour (solid) adds its e r towards the walls' velocity (closeWalls) in place of du.
// withMoments false: G and the walls' e r alone, for a sweep that reuses the M^-1 of its step.
template <bool withMoments = true>
void accumulate(DivergenceMoments& m, double e, double du, double dv, double rx, double ry, bool solid) noexcept {
  const double ex = e * rx, ey = e * ry;
  if (solid) {
    m.sx += ex;
    m.sy += ey;
  } else {
    m.gxx += du * ex;
    m.gxy += du * ey;
    m.gyx += dv * ex;
    m.gyy += dv * ey;
  }
  if constexpr (withMoments) {
    m.mxx += ex * rx;
    m.mxy += ex * ry;
    m.myy += ey * ry;
  }
}

// The walls as a free-slip wall at rest along their own mean direction s = sum e r: relative to
// the particle they move at du = -(u.s^) s^, its velocity into or off the wall only, so that a
// particle sliding along a wall, flat or curved, reads no divergence from it (as the kernel
// sum -u.s does not), and one closing in reads its approach.
inline void closeWalls(DivergenceMoments& m, double u, double v) noexcept {
  const double s2 = m.sx * m.sx + m.sy * m.sy;
  if (s2 <= 0.0) return;
  const double un = -(u * m.sx + v * m.sy) / s2, du = un * m.sx, dv = un * m.sy;
  m.gxx += du * m.sx;
  m.gxy += du * m.sy;
  m.gyx += dv * m.sx;
  m.gyy += dv * m.sy;
}

inline void add(DivergenceMoments& to, const DivergenceMoments& m) noexcept {
  to.gxx += m.gxx;
  to.gxy += m.gxy;
  to.gyx += m.gyx;
  to.gyy += m.gyy;
  to.mxx += m.mxx;
  to.mxy += m.mxy;
  to.myy += m.myy;
  to.sx += m.sx;
  to.sy += m.sy;
}

// The walls' share (walls = "integrated", solid_share.hpp): the solid's sum e r r^T and e r
// (closeWalls then closes them as it does the wall particles').
template <class Share>
void addSolidShare(DivergenceMoments& m, const Share& solid) noexcept {
  m.mxx += solid.mxx;
  m.mxy += solid.mxy;
  m.myy += solid.myy;
  m.sx += solid.sx;
  m.sy += solid.sy;
}

// (tr M / tr M_full) M_full M^-1 (symmetric; M_full = I / scale, the full kernel's), M's eigenvalues
// floored at floor: the fit's inverse scaled back to the kernel divergence's own strength.
struct InverseMoments {
  double xx = 0.0, xy = 0.0, yy = 0.0;
};

[[nodiscard]] inline InverseMoments flooredInverse(double mxx, double mxy, double myy, double floor, double scale) noexcept {
  // Eigenvalues of [[mxx, mxy], [mxy, myy]]: mean +- radius.
  const double mean = 0.5 * (mxx + myy), half = 0.5 * (mxx - myy);
  const double radius = std::sqrt(half * half + mxy * mxy);
  const double l1 = std::max(mean + radius, floor), l2 = std::max(mean - radius, floor);
  // Unit eigenvector of the larger eigenvalue (c, s); the other is (-s, c).
  double c = 1.0, s = 0.0;
  if (radius > 0.0) {
    const double angle = 0.5 * std::atan2(2.0 * mxy, mxx - myy);
    c = std::cos(angle);
    s = std::sin(angle);
  }
  const double strength = 0.5 * (l1 + l2) * scale;  // tr M / tr M_full in two dimensions
  const double i1 = strength / l1, i2 = strength / l2;
  return {c * c * i1 + s * s * i2, c * s * (i1 - i2), s * s * i1 + c * c * i2};
}

// tr(G M^-1), times the strength above.
[[nodiscard]] inline double correctedDivergence(const DivergenceMoments& m, const InverseMoments& inv) noexcept {
  return m.gxx * inv.xx + (m.gxy + m.gyx) * inv.xy + m.gyy * inv.yy;
}

}  // namespace wcmps
