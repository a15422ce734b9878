// The walls' share of a fluid particle's sums, integrated over the solid itself
// (`[mps] walls = "integrated"`): what the wall and dummy particles stand for, without them.
// Why: a lattice of wall particles cannot follow a bed whose radii are near the kernel's
// reach (the WES crest's 2 and 10 mm against r_e = 10.5-17.5 mm), and each particle's discrete
// kick along the wall is noise the bed rows ride on. Here each sum over the solid is the
// kernel integrated over the region behind the walls (midpoint quadrature at dl/8, the cells
// cut by the wall line weighed by the part behind it), tabulated once per case on a grid of
// dl/8 within reach of the walls and read by bilinear interpolation: a look-up per particle.
//
// Integral and lattice differ by about 1 % of n0 where the kernel is cut by a flat wall
// (a lattice sum is not a quadrature of the weight near its support's edge), and that
// difference, through rho0 c0^2, is kilopascals. So each integral carries the difference of
// the flat wall's dummy lattice (rows (k + shift) dl behind the line, the particle over a
// column) from the flat wall's integral at the same distance, in the frame of the nearest
// wall: on a flat wall every share equals today's dummy-layer sum for a particle on the
// lattice; on a curved one it is the exact solid's plus the flat wall's lattice correction.
//
// Every vector is a sum of f(r) r with r = x_solid - x_particle (the sweeps' dx, dy).
#pragma once

#include "wcmps/kernel.hpp"
#include "wcmps/wall_spec.hpp"

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace wcmps {

struct SolidShare {
  float n = 0.0f;                        // sum W, the number density's radius
  float mx = 0.0f, my = 0.0f;            // sum W r (the surface test's asymmetry)
  float sx = 0.0f, sy = 0.0f;            // sum (-W'/r) r: the conservative gradient's and divergence's
  float mxx = 0.0f, mxy = 0.0f, myy = 0.0f;  // sum (-W'/r) r r^T
  float gx = 0.0f, gy = 0.0f;            // sum (W / r^2) r: the velocity gradient of SPS, eq. (9)
  float nLaplacian = 0.0f;               // sum W at the Laplacian's radius
  float distance = std::numeric_limits<float>::infinity();  // to the wall line, > 0 on the fluid side
  float nx = 0.0f, ny = 0.0f;            // unit normal of the nearest wall, into the fluid
  // div n, the curvature of the wall's offset curve through the point (1/(R + d) beside a
  // convex wall of radius R, 0 beside a flat one, < 0 beside a concave one); taken over a
  // stencil of dl/2, so that a bed drawn as a polyline reads as the curve it samples.
  float curvature = 0.0f;
  [[nodiscard]] bool nearWall() const noexcept { return distance < std::numeric_limits<float>::infinity(); }
};

struct SolidShareSettings {
  double spacing = 0.0;      // dl, m
  double reDensity = 0.0;    // m
  double reLaplacian = 0.0;  // m
  double layerShift = 0.5;   // the dummy rows stand (k + shift) dl behind the wall line
  KernelShape shape = KernelShape::Wendland;
};

class SolidShareTable {
 public:
  SolidShareTable(const std::vector<WallSpec>& walls, const SolidShareSettings& settings);
  ~SolidShareTable();
  SolidShareTable(SolidShareTable&&) noexcept;
  SolidShareTable& operator=(SolidShareTable&&) noexcept;

  // The share at a point: interpolated within reach of a wall, zero (and an infinite
  // distance) beyond it. Thread-safe.
  [[nodiscard]] SolidShare at(double x, double y) const noexcept;

  // The same share summed directly at one point (no table): the integral over a finer
  // quadrature (dl / `subdivision`) plus the flat wall's lattice correction. For tests.
  [[nodiscard]] SolidShare direct(double x, double y, int subdivision) const;

  // The flat wall's dummy-lattice sums for a particle at distance d over a column (the
  // correction's reference, in the frame of a wall along x with the fluid above). For tests.
  [[nodiscard]] SolidShare flatLattice(double d) const;

  [[nodiscard]] std::size_t bytes() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wcmps
