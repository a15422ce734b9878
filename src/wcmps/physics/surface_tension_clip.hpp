// Tension only where the kernel is full ([project] beyond the paper, method §3):
// `negative_pressure = "interior"` keeps the negative EOS pressure (20) of a particle
// that has no free-surface particle (22) within r_e and clips it to zero otherwise.
// Why: next to the free surface n < n0 because the kernel is cut by the surface, not
// because the water is stretched; that deficit read as tension (-4.6 kPa at
// n = 0.98 n0 with c0 = 15.7 m/s, ten times the hydrostatic pressure of an ogee's head)
// sucks the surface in. In the interior a deficit is real stretching, and tension is
// what keeps water on a convex bed where its pressure must drop below the atmosphere's
// (a crest at H > H_d, the sharp upstream crest radius of the WES shape); clipped, the
// water there separates from the bed and bulks.
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

namespace wcmps {

// Sets p = 0 for every fluid, wall, fixed-inlet and buffer particle with p < 0 that is
// on the free surface or has a fluid or buffer surface particle within r_e.
void clipTensionNearSurface(Particles& ps, const NeighbourList& list, const OperatorConstants& k);

}  // namespace wcmps
