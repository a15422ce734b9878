// Pressure from the continuity equation ([project] beyond the paper, method §3):
// `[mps] density = "continuity"` replaces eqs. (5), (20) and (22) for fluid particles by
//   dp_i/dt = -rho0 c0^2 <div u>_i + delta h c0 <lap (p - p_h)>_i,
// the weakly compressible continuity equation with the linear state law p = c0^2 (rho - rho0)
// (the slope of eq. (20) at n = n0), and a pressure diffusion in the spirit of Molteni &
// Colagrossi 2009 / Antuono et al. 2010 (delta-SPH), whose pair difference
// p_j - p_i - rho0 g.(r_j - r_i) leaves the hydrostatic part alone (Fourtakis' correction).
//   <div u>_i = (d / n0) sum_j (u_j - u_i).r_ij W_ij / r_ij^2        (the MPS divergence)
// or, with the conservative pressure gradient (physics/pressure_term.hpp),
//   <div u>_i = (d / S) sum_j (u_j - u_i).r_ij (-W'(r_ij)) / r_ij,  S = sum_lattice(-W' r),
// the gradient's adjoint: then the work of the pressure forces is exactly the change of the
// elastic energy sum_i V p_i^2 / (2 rho0 c0^2), and an inviscid block keeps its energy
// (d/dt of n_i itself, scaled; tests/wcmps/test_pressure_evolution.cpp). The MPS divergence
// beside that gradient is not its adjoint, and the mismatch feeds particle noise.
//   <lap f>_i = (2d / (lambda n0)) sum_j (f_j - f_i) W_ij            (eq. (12)),
// both over r_e of the number density; h = r_e / 2. Wall and dummy particles count in the
// divergence at rest (u = 0); the diffusion runs between fluid and inlet particles only.
// Why: eq. (20) reads a kernel cut by the free surface as stretched water, so the paper's
// scheme must clip tension to zero and flag the surface by eq. (22). Water clipped so
// cannot hold a pressure below the atmosphere's where a convex bed asks for it (the ogee
// crest above H_d) and bulks there. Pressure carried by the continuity equation is zero at
// a free surface without any flag, so tension may be kept.
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/physics/eos.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

#include <vector>

namespace wcmps {

struct PressureEvolutionSettings {
  EquationOfState eos;     // rho0, c0 and the tension rule (clipped, floored or kept)
  double diffusion = 0.1;  // delta
  bool slopeDivergence = false;  // the conservative gradient's adjoint divergence (above)
  Vec2 gravity = Vec2(0.0, -9.81);
};

// p of each fluid particle from pOld (the pressures at the start of the step) advanced
// over dt with the velocities and positions now held, then the EOS's tension rule
// applied. Other particles are left alone.
void evolvePressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const PressureEvolutionSettings& settings, double dt, const std::vector<double>& pOld);

}  // namespace wcmps
