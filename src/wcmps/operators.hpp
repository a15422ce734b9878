// MPS differential operators, method §2, in their standard (phi_j - phi_i) form, for
// d = 2 space dimensions:
//   number density  n_i        = sum W(r_ij)                                     (5)
//   gradient        <grad phi> = d/n0 sum (phi_j - phi_i)/r^2 (r_j - r_i) W       (9)
//   divergence      <div u>    = d/n0 sum (u_j - u_i).(r_j - r_i)/r^2 W           (10)
//   Laplacian       <lap phi>  = 2d/(lambda n0) sum (phi_j - phi_i) W             (11)
// The solver uses fused variants of these sweeps; these plain forms are the
// reference they are tested against.
#pragma once

#include "wcmps/kernel.hpp"
#include "wcmps/neighbour_grid.hpp"

namespace wcmps {

inline constexpr double kDimensions = 2.0;

// Which neighbours a sum takes: dummy particles fill the support of the number
// density and the viscous term but carry no pressure (method §4).
enum class Neighbours { All, NoDummy };

inline bool takes(Neighbours which, Kind k) noexcept {
  return k != Kind::Storage && (which == Neighbours::All || k != Kind::Dummy);
}

[[nodiscard]] inline double numberDensity(const Particles& ps, const NeighbourGrid& grid, std::size_t i, double re) {
  double sum = 0.0;
  grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t, double, double, double r2) {
    sum += kernelWeight(std::sqrt(r2), re);
  });
  return sum;
}

[[nodiscard]] inline Vec2 gradient(const Particles& ps, const NeighbourGrid& grid, std::size_t i, const double* phi,
                                   double re, double n0, Neighbours which = Neighbours::All) {
  Vec2 sum = Vec2::Zero();
  grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t j, double dx, double dy, double r2) {
    if (!takes(which, ps.kind[j])) return;
    const double f = (phi[j] - phi[i]) / r2 * kernelWeight(std::sqrt(r2), re);
    sum += f * Vec2(dx, dy);
  });
  return (kDimensions / n0) * sum;
}

[[nodiscard]] inline double divergence(const Particles& ps, const NeighbourGrid& grid, std::size_t i, const double* u,
                                       const double* v, double re, double n0, Neighbours which = Neighbours::All) {
  double sum = 0.0;
  grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t j, double dx, double dy, double r2) {
    if (!takes(which, ps.kind[j])) return;
    sum += ((u[j] - u[i]) * dx + (v[j] - v[i]) * dy) / r2 * kernelWeight(std::sqrt(r2), re);
  });
  return (kDimensions / n0) * sum;
}

[[nodiscard]] inline double laplacian(const Particles& ps, const NeighbourGrid& grid, std::size_t i, const double* phi,
                                      double re, double n0, double lambda, Neighbours which = Neighbours::All) {
  double sum = 0.0;
  grid.forEachNeighbour(ps, i, ps.x[i], ps.y[i], re, [&](std::size_t j, double, double, double r2) {
    if (!takes(which, ps.kind[j])) return;
    sum += (phi[j] - phi[i]) * kernelWeight(std::sqrt(r2), re);
  });
  return (2.0 * kDimensions / (lambda * n0)) * sum;
}

}  // namespace wcmps
