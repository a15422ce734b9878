// Particle shifting (method §3, [project] beyond the paper): after each step every
// fluid particle moves a little down the gradient of the particle concentration,
//   delta r_i = -A h U dt grad C_i,    C_i = n_i / n0,  h = r_e / 2,
//   grad C_i = (1/n0) sum_j W'(r_ij) (r_i - r_j) / r_ij      (W of eq. (13)),
// a Fickian diffusion of particles in the form of Skillen et al. 2013 with the scale
// U of Sun et al. 2017 (delta+-SPH): U is the case's largest flow speed, so a still
// tank is shifted as gently as a flowing spillway. Wall, dummy and inlet particles
// count in C (the wall fills the kernel, so fluid is not pulled to it) but never move.
// The free surface (Lind et al. 2012): a particle flagged surface by eq. (22), or
// with a surface neighbour within r_e, keeps only the part of its shift along the
// surface, (I - n n) delta r with n = -grad C / |grad C|, so the surface does not
// diffuse outwards. Each shift is capped at a tenth of a spacing.
// Why: with tension clipped to zero (eq. (20) with p >= 0), nothing pulls a thinned
// region back together, so water bulks where its pressure wants to drop (the ogee
// crest); keeping tension without shifting clumps the particles (tensile
// instability). Shifting keeps the distribution uniform so tension can be kept.
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

struct ShiftingSettings {
  double coefficient = 2.0;  // A
  double speed = 0.0;        // U, m/s: the case's largest flow speed
  bool correctVelocity = true;  // u += (delta r . grad) u
  // > 0 (rho0): the pressure is a carried field (`density = "continuity"`) and moves with
  // the particle, p += delta r . grad p with grad p = -rho0 a_p (Particles::apx, apy, the
  // step's pressure acceleration). Without it a shifted particle keeps the pressure of
  // where it was: across the hydrostatic gradient the pool's pressure and its arrangement
  // drift apart. 0: the pressure is read from n anew each step (summation), nothing to carry.
  double pressureDensity = 0.0;
};

// Moves fluid particles by their shift, and their velocity with them when
// correctVelocity, their pressure when pressureDensity > 0.
void shiftParticles(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const ShiftingSettings& settings, double dt, Scratch& scratch);

}  // namespace wcmps
