// Wall pressure extrapolated from the fluid (method §4, solid walls; [project] choice
// beside the paper's EOS wall pressure), in the spirit of Adami, Hu & Adams 2012 for
// static walls:
//   p_w = sum_f (p_f + rho0 g.(r_w - r_f)) W(r_wf, r_e) / sum_f W(r_wf, r_e),
// the fluid's kernel-mean pressure carried hydrostatically to the wall particle. A wall
// particle's own number density then plays no part: its EOS pressure swings with how
// the wall lattice happens to meet the fluid (a curved crest, a corner) and pushes
// the first fluid row off or pulls it in. No fluid neighbour: p_w = 0.
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

// Overwrites p of every wall particle; tension clipped to zero when clampNegative.
void extrapolateWallPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                             const Vec2& gravity, bool clampNegative);

}  // namespace wcmps
