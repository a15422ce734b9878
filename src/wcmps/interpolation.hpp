// Kernel interpolation at an arbitrary point with Shepard normalisation,
//   phi(x) = sum_j phi_j W(|x - x_j|) / sum_j W(|x - x_j|),
// with the MPS kernel (13) at the number-density radius. Pressure takes every
// particle that carries one (fluid, wall, inflow buffer, fixed inlet; method §4);
// velocity takes the moving fluid (fluid, inflow buffer) only, so a point near a
// wall is not dragged to zero by the walls.
#pragma once

#include "wcmps/neighbour_grid.hpp"
#include "wcmps/particles.hpp"

namespace wcmps {

struct PointSample {
  double p = 0.0, u = 0.0, v = 0.0;
  double fluidWeight = 0.0;  // sum of W over fluid neighbours (0: no fluid near)
};

[[nodiscard]] PointSample interpolateAt(const Particles& ps, const NeighbourGrid& grid, const Vec2& point, double re);

}  // namespace wcmps
