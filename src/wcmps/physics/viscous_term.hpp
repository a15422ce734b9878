// The viscous part of the prediction, method eqs. (2)-(4), (11), (14):
//   a_visc,i = (2d / (lambda n0)) sum_j nu_ij (u_j - u_i) W(r_ij, r_e,lap),
// a Laplacian (11) with the pair viscosity nu_ij = (nu_i + nu_j)/2, where
// nu = nu_molecular + nu_t and nu_t is the Smagorinsky SPS viscosity (3)-(4) from
// the velocity gradient (9). Wall and dummy particles carry u = 0 (no slip) and
// take the fluid particle's own viscosity.
//
// With the wall law (23) on, a fluid particle whose nearest wall particle lies less
// than 1.5 dl from it along the wall normal (the first particle row: it sits one
// spacing from the wall particles) leaves its wall and dummy neighbours out of the
// Laplacian and feels the wall shear instead: a = -(u_tau^2 / dl) t sign(u.t),
// the force tau_w dl on a particle of volume dl^2, t the wall tangent. The law's y is
// the distance to the wall line: to the wall particle less wallDepth (dl/2 in the
// Geometry layout, where the first row sits dl/2 from the wall line).
// The shear is a drag -gamma u_t, gamma = u_tau^2 / (|u_t| dl), and is taken over the step
// exactly with gamma held: u_t becomes u_t exp(-gamma dt), i.e.
//   a = -(u_t / dt) (1 - exp(-gamma dt)) t,
// which is the explicit shear wherever gamma dt is small (the first row, 1e-4) and never
// turns the particle back. Why: in the sublayer gamma = nu / (y dl) has no bound as a
// particle nears the wall line; the explicit shear then reversed one on the 60 degree ogee's
// apron from 3.8 to -29 m/s in a single step (y about 2e-9 m, gamma dt 9).
#pragma once

#include "wcmps/physics/wall_law.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

struct ViscositySettings {
  double molecular = 1.0e-6;
  bool sps = true;
  double smagorinsky = 0.18;
  WallLaw wallLaw;
  double wallDepth = 0.0;  // m: how far the wall particles lie behind the wall line (layout)
};

// Fills scratch.nuEff for fluid particles; returns the largest value. solid (walls =
// "integrated", solid_share.hpp): the walls' share of the velocity gradient, a wall at
// rest, -u_i (sum_solid W r / r^2)^T.
double computeEffectiveViscosity(const Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                                 const ViscositySettings& s, Scratch& scratch,
                                 const std::vector<SolidShare>* solid = nullptr);

// Fills scratch.ax/ay with the viscous acceleration of every fluid particle over a step
// of dt (the wall law's shear is integrated over it; above). solid: the walls' share of the
// Laplacian, -nu_i u_i sum_solid W (no slip at a wall at rest, as the wall particles' u = 0),
// and the wall law's first row those within 1.5 dl less the layer depth of the wall line
// (where the first wall particles would stand), y the exact distance.
void viscousAcceleration(const Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                         const ViscositySettings& s, double dt, Scratch& scratch,
                         const std::vector<SolidShare>* solid = nullptr);

}  // namespace wcmps
