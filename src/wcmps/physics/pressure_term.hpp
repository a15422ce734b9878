// The pressure half of the WC-MPS step, method §3 steps 2-3:
//   n*_i from eq. (5) at the predicted positions, p_i from the equation of state
//   (20), p_i = 0 on the free surface (22), then the pressure acceleration
//   -(1/rho0) <grad p>_i of eq. (17) with the gradient (9).
// The gradient takes fluid and wall particles (dummy particles carry no pressure).
// With the Minimum form (Koshizuka & Oka), p_i in (9) is replaced by
// p^_i = min(p_i, min_j p_j), which keeps every pair force repulsive. Both forms
// are summed in one pass as  sum p_j e_ij - p^ sum e_ij,  e_ij = r_ij W / r^2.
// [project] The Symmetric form sums (p_i + p_j) e_ij: the pair forces are equal and
// opposite, so momentum is conserved; on a full lattice it equals (9) as well.
#pragma once

#include "wcmps/case.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/sweep_context.hpp"

namespace wcmps {

// n and p of fluid, wall, fixed-inlet and buffer particles (a buffer particle keeps
// its prescribed pressure where that is higher); surface flags. Returns max |n/n0 - 1| over
// fluid particles not on the free surface.
double numberDensityAndPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                                const EquationOfState& eos, double beta);

// scratch.px/py = -(1/rho0) <grad p> for fluid particles.
void pressureAcceleration(const Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                          PressureGradientForm form, Scratch& scratch);

}  // namespace wcmps
