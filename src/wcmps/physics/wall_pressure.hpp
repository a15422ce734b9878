// Wall pressure extrapolated from the fluid (method §4, solid walls; [project] choice
// beside the paper's EOS wall pressure), after Adami, Hu & Adams 2012 for static walls:
//   p_w = sum_f (p_f + rho0 g.(r_w - r_f)) W(r_wf, r_e) / sum_f W(r_wf, r_e),
// the fluid's kernel-mean pressure carried hydrostatically to the solid particle. A wall
// particle's own number density then plays no part: its EOS pressure swings with how
// the wall lattice happens to meet the fluid (a curved crest, a corner) and pushes
// the first fluid row off or pulls it in. No fluid neighbour: p_w = 0.
// `wall_pressure = "extrapolated"` gives it to the wall particles only (the dummy
// particles behind them carry none); "generalized" to every solid layer, which then all
// enter the pressure gradient, so the fluid near a wall sees a full, smooth pressure field
// across it (Adami et al.'s generalized wall). The generalized wall carries each fluid
// neighbour's pressure with that particle's own pressure gradient, -rho0 a_f (a_f its
// last step's pressure acceleration, Particles::apx), in place of the hydrostatic rho0 g:
//   p_w = sum_f (p_f + rho0 a_f.(r_f - r_w)) W / sum_f W,
// a first-order extension of the fluid's pressure field into the solid. Why: where the
// water turns over a convex bed its pressure falls towards the bed by rho u^2 / R per metre;
// the hydrostatic extension ignores that and gives the wall more pressure than the water
// next to it has, which pushes the bed rows off the crest and slows them (the ogee crest's
// bottom row and its C, mpsCases/README.md "Generalized walls"). In still water a_f = -g and
// both forms agree.
// `wall_pressure = "fitted"` gives every solid layer the value at r_w of the linear fit
// p0 + G.(r - r_w) to the fluid neighbours' pressures, weighted by W, its gradient held
// towards the hydrostatic rho0 g as if by fluid spread a quarter spacing across it:
//   minimise sum_f W (p0 + G.(r_f - r_w) - p_f)^2 + (sum_f W) l^2 |G - rho0 g|^2, l = dl/4.
// Why: a_f holds the wall's own pressure of the step before (the wall acts on a_f, a_f on
// the wall), a loop whose gain grows where the sheet is thin; the fit reads the gradient
// from the fluid's pressures alone. Where the fluid spreads over several rows the data set
// G (the crest's rho u^2 / R); where it is one row or a sliver at the deepest dummy layer,
// the hydrostatic gradient does. Exact for any linear pressure field spread in 2D.
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

enum class WallExtension {
  Hydrostatic,   // wall particles only, carried by rho0 g
  Acceleration,  // every solid layer, carried by each fluid neighbour's -rho0 a_f
  Fit,           // every solid layer, the regularized linear fit
};

// Whether the dummy layers carry a pressure too (and then enter the pressure gradient).
[[nodiscard]] constexpr bool carriesEveryLayer(WallExtension e) noexcept { return e != WallExtension::Hydrostatic; }

// Overwrites p of the solid particles as `extension` says (above; every layer but the
// hydrostatic one needs the dummy particles' neighbour lists: NeighbourList::build).
// Tension clipped to zero when clampNegative.
void extrapolateWallPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                             const Vec2& gravity, bool clampNegative, WallExtension extension);

}  // namespace wcmps
