// Lays a validated case out as particles (method §4, solid walls):
//  - each wall polyline gets wall particles at spacing dl and dummy layers behind
//    it, layer k at distance (k + s) dl along the normal (s = CaseConfig::cellShift():
//    1/2 in the Geometry layout, so the fluid's boundary is the wall line; 0 in the
//    paper's BedLine layout, wall particles on the line), so the kernel support of a
//    fluid particle next to the wall is filled; curved walls work the same way (the
//    offset curve is resampled; where a convex wall folds the offset onto itself the
//    folded points are dropped);
//  - fluid blocks fill the lattice (origin + (i + s, j + s) dl) on the fluid side of
//    the walls: every cell whose centre lies inside the block and behind no wall
//    (Geometry; a side off the lattice nodes rounds to the nearest cell), or every
//    node at least 0.75 dl from a wall (BedLine);
//  - the open boundaries add their inlet layers and the storage pool (boundaries/).
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/geometry/polyline.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/wall_distance.hpp"

#include <vector>

namespace wcmps {

void addWallParticles(Particles& ps, const WallSpec& wall, double spacing, int dummyLayers,
                      const WallDistance& allWalls, double shift, int subdivision = 1);
void addFluidBlock(Particles& ps, const FluidBlock& block, const CaseConfig& c, const WallDistance& walls);

[[nodiscard]] Particles buildParticles(const CaseConfig& c);

}  // namespace wcmps
