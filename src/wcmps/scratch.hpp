// The per-step scratch arrays the sweeps write into.
#pragma once

#include "wcmps/corrected_divergence.hpp"
#include "wcmps/solid_share.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wcmps {

// The first n entries of v set to value, on all threads (v grown to n where shorter): the
// sweeps' work arrays, a few MB each at 1e5 particles, whose serial fill was a fifth of a
// two-thread step.
template <class T>
void fillOnAllThreads(std::vector<T>& v, std::size_t n, const T& value) {
  if (v.size() < n) v.resize(n);
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < count; ++i) v[static_cast<std::size_t>(i)] = value;
}

// The per-particle sums of a sweep that visits each pair once (pair_sweep.hpp): each such
// sweep zeroes what it uses and reads its sums back before the next one starts. A particle's
// four sums lie together (one cache line holds two particles'): a pair adds to all of j's at once.
struct PairSum {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
};
struct PairSums {
  std::vector<PairSum> sum;
  std::vector<std::uint8_t> flag;
  std::vector<std::uint32_t> index;
  // The first n sums 0; the flags, held only by the sweeps that use them, likewise.
  void clear(std::size_t n) { fillOnAllThreads(sum, n, PairSum{}); }
  void clearFlags(std::size_t n) { fillOnAllThreads(flag, n, std::uint8_t{0}); }
  [[nodiscard]] std::size_t bytes() const noexcept {
    return sum.capacity() * sizeof(PairSum) + flag.capacity() + index.capacity() * sizeof(std::uint32_t);
  }
};

// Per-step scratch arrays, sized once, reused every step.
struct Scratch {
  std::vector<double> ax, ay;  // prediction: viscous + gravity acceleration
  std::vector<double> px, py;  // correction: pressure acceleration
  std::vector<double> nuEff;   // molecular + eddy viscosity, m^2/s
  std::vector<double> shiftX, shiftY;  // particle shifting, m
  std::vector<double> shiftU, shiftV;  // its velocity correction, m/s
  std::vector<double> pOld;            // density = "continuity": pressures at the start of the step
  std::vector<double> pAdded;          // density = "continuity": the correction's share of p
  std::vector<double> volume;          // particle_volume = "compressed": V / V0 at the particle's pressure
  std::vector<SolidShare> solid;       // walls = "integrated": each fluid particle's share of the walls, where it is now
  std::vector<DivergenceMoments> moments;     // divergence_correction: each fluid particle's G and M
  std::vector<InverseMoments> inverseMoments;  // its M^-1 near the surface (xx = 0 elsewhere)
  PairSums pairs;                      // the pair sweeps' sums
  [[nodiscard]] std::size_t bytes() const noexcept {
    std::size_t total = 0;
    for (const auto* a : {&ax, &ay, &px, &py, &nuEff, &shiftX, &shiftY, &shiftU, &shiftV, &pOld, &pAdded, &volume}) total += a->capacity() * sizeof(double);
    return total + solid.capacity() * sizeof(SolidShare) + moments.capacity() * sizeof(DivergenceMoments) +
           inverseMoments.capacity() * sizeof(InverseMoments) + pairs.bytes();
  }
  void resize(std::size_t n) {
    // shift*: by shiftParticles, pOld, pAdded, volume: by assignment, when used
    for (auto* a : {&ax, &ay, &px, &py, &nuEff}) a->resize(n);
  }
};

}  // namespace wcmps
