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
// [project] The Conservative form (`pressure_gradient = "conservative"`) sums
// (p_i + p_j) r_ij (-W'(r_ij)) / r_ij with the normalisation d / sum_lattice(-W' r) in
// place of (p_i + p_j) r_ij W / r^2 and d / n0. It is exact for a linear pressure on the
// full lattice like (9), and it is minus the derivative of sum_i Phi(n_i) with
// Phi' proportional to p(n) (eq. (20)): the pressure force of a Hamiltonian particle system
// (after Suzuki et al. 2007's Hamiltonian MPS), so an inviscid block keeps its energy. With
// W/r the pair force is not the derivative of any function of the n_i: a free block gains
// 22 % of its energy in 0.4 acoustic times at either time step
// (tests/wcmps/physics/test_conservative_gradient.cpp); in a flow that energy is particle noise,
// which the viscous terms and the walls then take out of the mean flow.
// [project] Artificial pressure (`[mps] tensile_correction = epsilon`, Monaghan 2000): each
// pair term gains (R_i + R_j) f_ij^4 in the pair sum's place, R = epsilon max(-p, 0),
// f = W(r_ij) / W(dl); a repulsion felt only where a particle under tension comes closer
// than about a spacing to another, wall and dummy particles included, and which cancels on
// a regular lattice. Why: the pressure-carrying walls and the kept tension of the
// generalized preset let two particles at -450 and -270 Pa close in to 0.1 dl beside the 60
// degree ogee's face (the Wendland weight's slope vanishes at r = 0, so nothing stops them)
// until one leaves at 54 m/s. How large epsilon must be depends on the kernel's width:
// tests/wcmps/physics/test_pressure_term.cpp.
// [project] Corrected pairs (`[mps] divergence_correction`, corrected_divergence.hpp): with the
// conservative form each pair of fluid particles sums (A_i p_i + A_j p_j) e_ij r_ij in place of
// (p_i + p_j) e_ij r_ij, A the scaled inverse moments evolvePressure left beside the surface
// (I elsewhere): the adjoint of the corrected divergence, so that their pair keeps an inviscid
// block's energy and momentum as the plain pair does.
// [project] Wall force "normal" (`[mps] wall_force`): a wall particle's term keeps only
// the part of r_ij along the wall's normal at j, so a wall pushes the water off but
// never along. Why: a row sliding over the wall lattice meets a tangential force that
// changes sign every spacing; on the way it converts the row's momentum into particle
// noise. Measured on a flat channel (h = 0.06 m, u = 1 m/s, dl = 0.01 m, no viscosity,
// no turbulence model, no wall law): after 1 m the bottom row runs at 0.61 m/s and the
// surface at 0.87 with the pairwise wall force, 1.02 and 1.02 with the normal one.
// [project] Compressed volumes (`[mps] particle_volume = "compressed"`): each term e_ij
// weighs j's volume at its pressure, V_j / V0 = 1 / (1 + p_j / (rho0 c0^2)), and the sum
// i's, so that the pair force is (p_i + p_j) V_i V_j (as SPH's m / rho), where the lattice
// operator takes every particle at V0. Why: water compressed by its weight packs its rows
// closer, the more so the deeper, and at V0 the sum holds such a column up with about four
// times p / (rho0 c0^2) too much (once for rho0 in place of rho, the rest from the packing:
// tests/wcmps/physics/test_pressure_term.cpp), so still water's pressure settles below the
// weight above it (0.4-0.9 % beside the bump of a 0.3 m tank with c0 = 24 m/s:
// tests/wcmps/test_bump_tank.cpp). The pair force is then no longer exactly the derivative
// of the potential above; the difference is of order p / (rho0 c0^2).
#pragma once

#include "wcmps/physics/eos.hpp"
#include "wcmps/physics/pressure_settings.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

// n and p of fluid, wall, fixed-inlet and buffer particles (a buffer particle keeps
// its prescribed pressure where that is higher); surface flags: eq. (22), and with
// asymmetry > 0 also |sum_j W_ij r_ij| > asymmetry dl sum_j W_ij (free_surface.hpp).
// Returns max |n/n0 - 1| over fluid particles not on the free surface.
// solid (walls = "integrated", solid_share.hpp): each fluid and buffer particle's share of
// the walls, added to its sums in place of wall and dummy neighbours (there are none).
double numberDensityAndPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                                const EquationOfState& eos, const PressureSettings& s,
                                const std::vector<SolidShare>* solid = nullptr);

// scratch.px/py = -(1/rho0) <grad p> for fluid particles in the form s.form; wallNormalOnly:
// the wall particles' terms along their normal only (above); corrected: the sum multiplied by the
// corrective matrix L_i = [(d/norm) sum_j e_ij r_ij r_ij^T]^-1 (Randles & Libersky 1996;
// Khayyer & Gotoh's corrected MPS), with which the Difference form is exact for a linear
// pressure on any particle arrangement, a cut kernel at the free surface included.
// solid (walls = "integrated"): the walls' share from the solid itself, with the mirror
// pressure p_w(x) = p_i + grad p . (x - x_i), the generalized walls' extension taken from the
// particle itself (after Adami et al. 2012 and polygon-wall MPS): the solid's part of the sum is
// then (p_i - pRef) sum_solid e r + rho0 (sum_solid e r r^T) a_m,i, two looked-up moments, with
// a_m = -grad p / rho0 as s.mirror chooses (pressure_settings.hpp: the wall's kinematics along
// its normal and the particle's last pressure acceleration along the wall by default). The
// artificial pressure has no wall pairs there.
void pressureAcceleration(const Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                          const PressureSettings& s, Scratch& scratch, const std::vector<SolidShare>* solid = nullptr);

}  // namespace wcmps
