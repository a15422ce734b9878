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
// across it (Adami et al.'s generalized wall).
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

// Overwrites p of every wall particle, and of every dummy particle when withDummies (their
// neighbour lists must then be built: NeighbourList::build); tension clipped to zero when
// clampNegative.
void extrapolateWallPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                             const Vec2& gravity, bool clampNegative, bool withDummies = false);

}  // namespace wcmps
