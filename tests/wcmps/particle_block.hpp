// A block of particles for the sweep tests: a jittered fluid lattice, optionally over a
// flat wall with dummy layers, with its grid, neighbour lists and operator constants.
#pragma once

#include "wcmps/lattice_constants.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/scratch.hpp"

#include <algorithm>
#include <random>

namespace wcmps::test {

constexpr double kDl = 0.01;

// A block of fluid, n x m particles on a lattice jittered by +-jitter dl, over a flat
// wall at y = -wallDepth (wall layer, then dummy layers below) when withWall.
struct Scene {
  Particles ps;
  NeighbourGrid grid;
  NeighbourList list;
  OperatorConstants k;
  Scratch scratch;
};

inline Scene makeScene(int n, int m, double jitter, bool withWall, double wallDepth = 0.0, int dummyLayers = 3) {
  Scene s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  // The wall line is y = 0: the first fluid row sits dl/2 above it when the wall
  // particles lie dl/2 behind it (Geometry layout), dl above it when they lie on it.
  const double y0 = withWall ? (wallDepth > 0.0 ? 0.5 : 1.0) * kDl : 0.0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) s.ps.add(Kind::Fluid, Vec2((i + u(rng)) * kDl, y0 + (j + u(rng)) * kDl));
  if (withWall)
    for (int layer = 0; layer <= dummyLayers; ++layer)
      for (int i = -4; i < n + 4; ++i) {
        s.ps.add(layer == 0 ? Kind::Wall : Kind::Dummy, Vec2(i * kDl, -wallDepth - layer * kDl));
        if (layer == 0) s.ps.nx.back() = 0.0f, s.ps.ny.back() = 1.0f;
      }
  s.k.spacing = kDl;
  s.k.reDensity = 2.1 * kDl;
  s.k.reLaplacian = 3.1 * kDl;
  s.k.density = latticeConstants(kDl, s.k.reDensity);
  s.k.laplacian = latticeConstants(kDl, s.k.reLaplacian);
  const double cell = s.k.reLaplacian + kDl;
  s.grid = NeighbourGrid(Box{Vec2(-0.1, -0.1), Vec2(n * kDl + 0.1, m * kDl + 0.1)}, cell);
  s.grid.update(s.ps);  // may reorder the particles: fields are set after it
  s.list.build(s.ps, s.grid, cell);
  s.scratch.resize(s.ps.size());
  return s;
}

// |a - b| / |b|: how far a sweep's vector is from its reference operator's.
inline double relativeDifference(const Vec2& a, const Vec2& b) { return (a - b).norm() / std::max(1e-300, b.norm()); }

}  // namespace wcmps::test
