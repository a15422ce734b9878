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

void NeighbourList::build(const Particles& ps, const NeighbourGrid& grid, double nearRadius, double nearSkin,
                          double farRadius, double farSkin, bool withDummies) {
  const std::size_t count = grid.activeCount();
  first_.resize(count);
  size_.resize(count);
  nearSize_.resize(count);
  nearBelow_.resize(count);
  farBelow_.resize(count);
  near2_ = nearRadius * nearRadius;
  const double near2 = (nearRadius + nearSkin) * (nearRadius + nearSkin);
  const double far2 = std::max(near2, (farRadius + farSkin) * (farRadius + farSkin));
  // One buffer per thread; those of threads no longer used (a run that dropped to fewer,
  // thread_governor.hpp) are let go.
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  chunks_.resize(threads);
  used_.assign(chunks_.size(), 0);
  std::size_t bandwidth = 0;
  bool complete = true;
#pragma omp parallel reduction(max : bandwidth) reduction(&& : complete)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = count * t / nt, hi = count * (t + 1) / nt;
    // The buffer's size is its capacity (grown when a compressed region needs more, never
    // shrunk; so it settles near what the lists use); `used` is the fill.
    std::vector<std::uint32_t>& buffer = chunks_[t];
    std::vector<std::uint32_t> farPart;  // one particle's far part, appended after its near part
    std::size_t used = 0;
    const double* xs = ps.x.data();
    const double* ys = ps.y.data();
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t before = used;
      nearSize_[i] = 0;
      nearBelow_[i] = 0;
      farBelow_[i] = 0;
      // A particle in the grid without a list of its own may be in others' (a dummy).
      complete = complete && runsSweeps(ps.kind[i], withDummies);
      if (runsSweeps(ps.kind[i], withDummies)) {
        NeighbourGrid::IndexRange rows[3];
        const int nrows = grid.blockRows(xs[i], ys[i], rows);
        std::size_t candidates = 0;
        for (int r = 0; r < nrows; ++r) candidates += rows[r].end - rows[r].begin;
        if (used + candidates > buffer.size()) {
          // Grown to what the lists so far forecast for the whole chunk (one or two moves
          // on the first build, each holding the old and the new buffer at once), by an
          // eighth at least.
          const std::size_t forecast = used / (i - lo + 1) * (hi - lo) * 17 / 16;
          buffer.resize(std::max({buffer.size() + buffer.size() / 8, used + candidates, forecast}));
        }
        if (farPart.size() < candidates) farPart.resize(candidates);
        std::uint32_t* out = buffer.data() + used;
        std::uint32_t* farOut = farPart.data();
        const double xi = xs[i], yi = ys[i];
        const auto self = static_cast<std::uint32_t>(i);
        for (int r = 0; r < nrows; ++r)
          for (std::uint32_t j = rows[r].begin; j < rows[r].end; ++j) {
            const double dx = xs[j] - xi, dy = ys[j] - yi, r2 = dx * dx + dy * dy;
            // written always, kept only when inside: no branch in the loop
            *out = j;
            out += (r2 < near2) & (j != self);
            *farOut = j;
            farOut += (r2 >= near2) & (r2 < far2);
          }
        const auto nearCount = static_cast<std::size_t>(out - (buffer.data() + before));
        nearSize_[i] = static_cast<std::uint32_t>(nearCount);
        // Each part is in increasing index order (the rows of cells in turn).
        const std::uint32_t* nearPart = buffer.data() + before;
        const std::uint32_t* farFirst = farPart.data();
        const auto nearBelow = static_cast<std::size_t>(std::lower_bound(nearPart, static_cast<const std::uint32_t*>(out), self) - nearPart);
        const auto farBelow = static_cast<std::size_t>(std::lower_bound(farFirst, static_cast<const std::uint32_t*>(farOut), self) - farFirst);
        nearBelow_[i] = static_cast<std::uint32_t>(nearBelow);
        farBelow_[i] = static_cast<std::uint32_t>(farBelow);
        if (nearCount > nearBelow) bandwidth = std::max<std::size_t>(bandwidth, nearPart[nearCount - 1] - self);
        if (static_cast<std::size_t>(farOut - farFirst) > farBelow) bandwidth = std::max<std::size_t>(bandwidth, farOut[-1] - self);
        out = std::copy(farPart.data(), farOut, out);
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
  bandwidth_ = bandwidth;
  complete_ = complete;
}

std::size_t NeighbourList::entries() const noexcept {
  std::size_t total = 0;
  for (const std::size_t u : used_) total += u;
  return total;
}

std::size_t NeighbourList::bytes() const noexcept {
  std::size_t total = first_.capacity() * sizeof(const std::uint32_t*) +
                      (size_.capacity() + nearSize_.capacity() + nearBelow_.capacity() + farBelow_.capacity()) *
                          sizeof(std::uint32_t);
  for (const auto& c : chunks_) total += c.size() * sizeof(std::uint32_t);
  return total;
}

}  // namespace wcmps
