// What every particle sweep of a time step needs: the particles, the neighbour
// grid and the constants of the operators (SPEC §2).
#pragma once

#include "wcmps/lattice_constants.hpp"
#include "wcmps/neighbours.hpp"
#include "wcmps/particles.hpp"

#include <omp.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace wcmps {

struct OperatorConstants {
  double spacing = 0.0;
  double reDensity = 0.0;    // m, number density / gradient / divergence
  double reLaplacian = 0.0;  // m
  LatticeConstants density;    // n0 at reDensity
  LatticeConstants laplacian;  // n0 and lambda at reLaplacian
};

// Per-step scratch arrays, sized once, reused every step.
// The sweeps also keep their running sums here (the velocity gradient's four in
// ax, ay, px, py before the viscous sweep overwrites them; the Laplacian's fluid
// and wall parts in ax, ay and px, py).
struct Scratch {
  std::vector<double> ax, ay;  // prediction: viscous + gravity acceleration
  std::vector<double> px, py;  // correction: pressure acceleration
  std::vector<double> nuEff;   // molecular + eddy viscosity, m^2/s
  // Sized on first use only: the wall law's nearest wall particle, the minimum
  // gradient form's sum e_ij and min p_j.
  std::vector<double> nearR2;
  std::vector<std::uint32_t> nearJ;
  std::vector<double> s0x, s0y, pMin;
  void resize(std::size_t n) {
    for (auto* a : {&ax, &ay, &px, &py, &nuEff}) a->resize(n);
    for (auto* a : {&nearR2, &s0x, &s0y, &pMin})
      if (!a->empty()) a->resize(n);
    if (!nearJ.empty()) nearJ.resize(n);
  }
  [[nodiscard]] std::size_t bytes() const noexcept {
    std::size_t b = nearJ.capacity() * sizeof(std::uint32_t);
    for (const auto* a : {&ax, &ay, &px, &py, &nuEff, &nearR2, &s0x, &s0y, &pMin}) b += a->capacity() * sizeof(double);
    return b;
  }
};

// Whether storage particles lie among the particles in cells: right after a sort
// they do not (they are sorted past the cells); the open boundaries release
// particles mid-array at the end of a step. The sweeps leave storage particles out
// of every sum; they test each neighbour's kind for it only when this is true.
[[nodiscard]] inline bool storageInCells(const Particles& ps, const NeighbourGrid& grid) noexcept {
  const auto storage = static_cast<unsigned char>(Kind::Storage);
  return grid.activeCount() > 0 && std::memchr(ps.kind.data(), storage, grid.activeCount()) != nullptr;
}

// The particles that take sums: fluid (all four sweeps), wall and fixed inlet
// particles (number density). The lists keep the pairs with at least one of them.
inline constexpr unsigned kSumKinds = kindBit(Kind::Fluid) | kindBit(Kind::Wall) | kindBit(Kind::InflowFixed);

// Symmetric sweeps over the half lists (neighbours.hpp). Each pair (i, j), i < j,
// is evaluated once, in i's list, and its terms go to both particles. Threads own
// contiguous index ranges [begin, end) and write only to their own particles: the
// terms of a pair whose j lies in a later thread's range are added by that thread,
// which first scans the lists of the particles below its range (at most maxDelta
// below) for pairs reaching into it. Every particle thus receives its terms in
// increasing order of the lower particle of the pair, then its own list's, whatever
// the number of threads: the sums do not depend on the thread count.
struct SweepRange {
  std::size_t begin = 0, end = 0, scanFrom = 0;
};

// Inside an OpenMP parallel region: this thread's range.
[[nodiscard]] inline SweepRange sweepRange(std::size_t n, std::size_t maxDelta) noexcept {
  const auto t = static_cast<std::size_t>(omp_get_thread_num());
  const auto teams = static_cast<std::size_t>(omp_get_num_threads());
  SweepRange r;
  r.begin = n * t / teams;
  r.end = n * (t + 1) / teams;
  r.scanFrom = r.begin > maxDelta ? r.begin - maxDelta : 0;
  return r;
}

// Lists that serve a sweep of radius r at the current positions: the step's lists
// when they do (see NeighbourGrid::listsServe), else lists built now at radius r.
// Lists never hold storage particles; if some lie in the cells (released since the
// lists were built), the lists are rebuilt.
inline const NeighbourLists& listsFor(const Particles& ps, const NeighbourGrid& grid, double r) {
  if (!grid.listsServe(r) || storageInCells(ps, grid)) grid.buildLists(ps, r, r, kSumKinds);
  return grid.lists();
}

}  // namespace wcmps
