// Sweeps that evaluate each pair once. A sum over pairs whose term for j is the term for i
// with the roles exchanged (W_ij = W_ji; r_ji = -r_ij) is computed from the lower index of
// the pair and added to both: half the distances, square roots and weights of a sweep over
// both sides of every list (measured: bench/README.md, "Each pair once").
//
// forEachPairFrom(ps, list, i, radius2, f) calls f(j, dx, dy, r2) for the pairs a sweep
// visits from i: the j > i of i's list within sqrt(radius2) at the particles' current
// positions, and the j < i that have no list of their own (dummies without a pressure, which
// never visit i themselves). (dx, dy) = x_j - x_i.
//
// forEachInPairOrder(list, body) calls body(i) for every i of the lists, on all threads:
// consecutive i in blocks at least the lists' bandwidth long, the even blocks at once and
// then the odd ones, so that no two threads add to the same j at the same time (a block
// writes to itself and to the next). Each particle's sums take their terms in the same
// order whichever thread runs a block and however many there are: results do not depend
// on the thread count.
#pragma once

#include "wcmps/neighbour_list.hpp"
#include "wcmps/particles.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace wcmps {

namespace detail {
// The pairs of one part of i's list within sqrt(radius2); unlisted: only the j without a
// list. Positions and bounds by value: read through references, the compiler reloaded them
// after every store of the sweep (a byte store may alias anything).
template <bool unlisted, class F>
inline void visitPairs(NeighbourList::Range range, const NeighbourList& list, const double* x, const double* y, double xi,
                       double yi, double radius2, F& f) {
  for (const std::uint32_t j : range) {
    if constexpr (unlisted) {
      if (list.sizeOf(j) != 0) continue;  // it visits i itself
    }
    const double dx = x[j] - xi, dy = y[j] - yi, r2 = dx * dx + dy * dy;
    if (r2 < radius2) f(static_cast<std::size_t>(j), dx, dy, r2);
  }
}
}  // namespace detail

// Always inlined into its sweep: out of line (GCC's choice once a sweep has several
// instantiations) a call a particle cost the step 4-5 % (ogee45_H100, one thread).
template <class F>
[[gnu::always_inline]] inline void forEachPairFrom(const Particles& ps, const NeighbourList& list, std::size_t i, double radius2, F&& f) {
  const double* x = ps.x.data();
  const double* y = ps.y.data();
  const double xi = x[i], yi = y[i];
  const bool near = list.withinNear(radius2);
  if (!list.complete()) {
    detail::visitPairs<true>(list.nearBelow(i), list, x, y, xi, yi, radius2, f);
    if (!near) detail::visitPairs<true>(list.farBelow(i), list, x, y, xi, yi, radius2, f);
  }
  detail::visitPairs<false>(list.nearAbove(i), list, x, y, xi, yi, radius2, f);
  if (!near) detail::visitPairs<false>(list.farAbove(i), list, x, y, xi, yi, radius2, f);
}

// The most blocks forEachInPairOrder cuts the lists into: eight a phase, for up to eight threads.
inline constexpr std::size_t kPairBlocks = 16;

template <class Body>
void forEachInPairOrder(const NeighbourList& list, Body&& body) {
  const std::size_t count = list.count();
  const std::size_t width = std::max<std::size_t>(list.bandwidth(), 1);
  // The blocks depend on the lists alone, not on the thread count: each particle's sums
  // then take their terms in one order on any number of threads, and a run that changes
  // its count (thread_governor.hpp) ends as the one-thread run does, byte for byte.
  std::size_t blocks = std::min(kPairBlocks, count / width);
  blocks -= blocks % 2;
  if (blocks < 2) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  const auto pairsOfBlocks = static_cast<long>(blocks / 2);
#pragma omp parallel
  for (std::size_t phase = 0; phase < 2; ++phase) {
#pragma omp for schedule(static)
    for (long b = 0; b < pairsOfBlocks; ++b) {
      const std::size_t block = 2 * static_cast<std::size_t>(b) + phase;
      const std::size_t last = count * (block + 1) / blocks;
      for (std::size_t i = count * block / blocks; i < last; ++i) body(i);
    }
  }
}

}  // namespace wcmps
