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
// (d/dt of n_i itself, scaled; tests/wcmps/physics/test_pressure_evolution.cpp). The MPS divergence
// beside that gradient is not its adjoint, and the mismatch feeds particle noise.
//   <lap f>_i = (2d / (lambda n0)) sum_j (f_j - f_i) W_ij            (eq. (12)),
// both over r_e of the number density; h = r_e / 2. Wall and dummy particles count in the
// divergence at rest (u = 0); the diffusion runs between fluid particles only: an inlet
// buffer's prescribed pressure taken into it acts as a fixed pressure on the pool, which
// the diffusion then drains or fills without moving a particle (the ogee's pool settled
// 2-4 % denser than its pressure says, the more so the larger delta).
// `volume_relaxation = m` (> 0) adds -(p_i - rho0 c0^2 (d / S) (n_i - n0)) / tau, tau = m r_e^2 / nu_p
// (nu_p = delta h c0, the diffusivity), for every fluid particle with no free-surface particle
// within r_e (d / S the divergence's scale above, so that the target is the pressure the
// divergence term alone gives n): the pressure relaxes to the water's volume over the time the diffusion takes to
// cross the kernel, so that what the diffusion moves cannot pile up as a denser or looser
// arrangement at the pressure the flow wants. Where the kernel is cut by the surface n says
// nothing about the volume, and the evolved pressure stands alone. A particle with less than
// half its kernel filled (n < n0 / 2: spray, or the edge of a convex surface; a flat surface's
// particles have a little more) has the atmosphere's pressure, 0, the free surface's own
// condition: on the 60 degree ogee, spray particles off the toe carried up to 24 kPa and
// -0.85 kPa and threw the next particle they met out of the domain.
// `density_diffusion_reach = "interior"` (diffusionInterior) leaves out of the diffusion every pair
// with a particle flagged free surface (eq. (22)). Why: a surface particle's kernel is cut, and
// the pressure that holds it up against gravity through the cut gradient is not the one the
// hydrostatic pair difference asks of it; the diffusion, over a kernel's width in some
// hundredths of a second, pulls it there anyway, and the row sinks into the one below with
// nothing to take it back (docs/validation/particle-volume.md, "The surface rows sink"). Left
// to the continuity equation the surface rows keep the pressure of their own arrangement.
// `divergence_correction` (divergenceCorrection) replaces, for every fluid particle with a
// free-surface particle within r_e, the divergence sum by the fit through the corrective
// matrix of corrected_divergence.hpp (its M^-1 kept in scratch.inverseMoments for
// addCorrectionDivergence and the pressure term's adjoint pair). Why: a sheet thinner than the
// kernel that speeds up reads as expanding under the kernel sum, and its pressure falls below
// the atmosphere's (docs/validation/divergence-correction.md).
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
  double volumeRelaxation = 0.0;  // > 0: the interior's pressure relaxed to its volume (above)
  double sprayFraction = 0.5;     // p = 0 where n < sprayFraction n0 (above); 0: never
  bool diffusionInterior = false;  // the diffusion only between particles not flagged free surface (above)
  bool divergenceCorrection = false;  // near the surface, the divergence through M^-1 (below)
};

// p of each fluid particle from pOld (the pressures at the start of the step) advanced
// over dt with the velocities and positions now held, then the EOS's tension rule
// applied; reads n and the surface flags the number density sweep left at these positions.
// Other particles are left alone.
// solid (walls = "integrated", solid_share.hpp): the walls' share of the divergence, a wall
// at rest, -u_i . sum_solid e r.
void evolvePressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const PressureEvolutionSettings& settings, double dt, const std::vector<double>& pOld,
                    Scratch& scratch, const std::vector<SolidShare>* solid = nullptr);

// The pressure's share of the correction's motion: evolvePressure advances p with the
// predicted velocities u*, but the particles move with u^{t+1} = u* + du (eq. (17)), so
// p_i += -rho0 c0^2 dt <div du>_i (du = dt * acceleration, fluid particles only; others 0).
// Why: without it p and the particle arrangement drift apart wherever div du does not
// vanish, i.e. at every wall, where du points off the wall and the wall's is zero: the
// ogee's pool, at the case spacing, settled 3 % denser than its hydrostatic pressure says.
// ax, ay: scratch.px, py (the pressure acceleration of the step); scratch.pAdded is the work array.
void addCorrectionDivergence(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                             const PressureEvolutionSettings& settings, double dt, Scratch& scratch,
                             const std::vector<SolidShare>* solid = nullptr);

}  // namespace wcmps
