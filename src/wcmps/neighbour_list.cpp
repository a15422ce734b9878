#include "wcmps/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>

namespace wcmps {

namespace {
bool runsSweeps(Kind k, bool withDummies) noexcept {
  return k == Kind::Fluid || k == Kind::Wall || k == Kind::InflowFixed || k == Kind::InflowBuffer ||
         (withDummies && k == Kind::Dummy);
}
}  // namespace

void NeighbourList::build(const Particles& ps, const NeighbourGrid& grid, double radius,
                          std::size_t expectedPerParticle, bool withDummies) {
  const std::size_t count = grid.activeCount();
  first_.resize(count);
  size_.resize(count);
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  if (chunks_.size() < threads) chunks_.resize(threads);
  used_.assign(chunks_.size(), 0);
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = count * t / nt, hi = count * (t + 1) / nt;
    // The buffer's size is its capacity (grown, never shrunk); `used` is the fill.
    std::vector<std::uint32_t>& buffer = chunks_[t];
    // The lattice count (above the mean of a flowing scene: 23-27 at radius 3.1 dl
    // against 31); grown by an eighth when a compressed region needs more, so it
    // settles after a few steps and memory stays near what the lists use.
    if (buffer.empty()) buffer.resize((hi - lo) * expectedPerParticle + 1024);
    std::size_t used = 0;
    const double r2max = radius * radius;
    const double* xs = ps.x.data();
    const double* ys = ps.y.data();
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t before = used;
      if (runsSweeps(ps.kind[i], withDummies)) {
        NeighbourGrid::IndexRange rows[3];
        const int nrows = grid.blockRows(xs[i], ys[i], rows);
        std::size_t candidates = 0;
        for (int r = 0; r < nrows; ++r) candidates += rows[r].end - rows[r].begin;
        if (used + candidates > buffer.size()) buffer.resize(std::max(buffer.size() + buffer.size() / 8, used + candidates));
        std::uint32_t* out = buffer.data() + used;
        const double xi = xs[i], yi = ys[i];
        const auto self = static_cast<std::uint32_t>(i);
        for (int r = 0; r < nrows; ++r)
          for (std::uint32_t j = rows[r].begin; j < rows[r].end; ++j) {
            const double dx = xs[j] - xi, dy = ys[j] - yi;
            *out = j;  // written always, kept only when inside: no branch in the loop
            out += (dx * dx + dy * dy < r2max) & (j != self);
          }
        used = static_cast<std::size_t>(out - buffer.data());
      }
      size_[i] = static_cast<std::uint32_t>(used - before);
    }
    used_[t] = used;
    // Pointers only now: growing may have moved the buffer.
    const std::uint32_t* next = buffer.data();
    for (std::size_t i = lo; i < hi; ++i) {
      first_[i] = next;
      next += size_[i];
    }
  }
}

std::size_t NeighbourList::entries() const noexcept {
  std::size_t total = 0;
  for (const std::size_t u : used_) total += u;
  return total;
}

std::size_t NeighbourList::bytes() const noexcept {
  std::size_t total = first_.capacity() * sizeof(const std::uint32_t*) + size_.capacity() * sizeof(std::uint32_t);
  for (const auto& c : chunks_) total += c.size() * sizeof(std::uint32_t);
  return total;
}

}  // namespace wcmps
