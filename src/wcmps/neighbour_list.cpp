#include "wcmps/neighbour_list.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace wcmps {

namespace {
bool runsSweeps(Kind k, bool withDummies) noexcept {
  return k == Kind::Fluid || k == Kind::Wall || k == Kind::InflowFixed || k == Kind::InflowBuffer ||
         (withDummies && k == Kind::Dummy);
}
}  // namespace

// One particle's list gathered: its near part (within near2, itself left out) and its far
// part (beyond near2, within far2), each in increasing index order (the rows of cells in
// turn). Both ways of building the lists gather them here, so they agree exactly.
struct NeighbourList::Gatherer {
  std::vector<std::uint32_t> nearPart, farPart;
  std::size_t nearCount = 0, farCount = 0;

  // Gathers i's list; false (nothing gathered) for a particle without a list of its own.
  // reach.solidPairs false: a wall or dummy particle's list leaves the other wall and dummy
  // particles out.
  bool operator()(const Particles& ps, const NeighbourGrid& grid, std::size_t i, const Reach& reach) {
    nearCount = farCount = 0;
    if (!runsSweeps(ps.kind[i], reach.withDummies)) return false;
    if (!reach.solidPairs && isSolid(ps.kind[i])) {
      gatherWith<true>(ps, grid, i, reach.near2, reach.far2);
    } else {
      gatherWith<false>(ps, grid, i, reach.near2, reach.far2);
    }
    return true;
  }
  template <bool fluidOnly>
  void gatherWith(const Particles& ps, const NeighbourGrid& grid, std::size_t i, double near2, double far2) {
    NeighbourGrid::IndexRange rows[3];
    const int nrows = grid.blockRows(ps.x[i], ps.y[i], rows);
    std::size_t candidates = 0;
    for (int r = 0; r < nrows; ++r) candidates += rows[r].end - rows[r].begin;
    if (nearPart.size() < candidates) nearPart.resize(candidates), farPart.resize(candidates);
    std::uint32_t *nearOut = nearPart.data(), *farOut = farPart.data();
    const double xi = ps.x[i], yi = ps.y[i];
    for (int r = 0; r < nrows; ++r)
      for (std::uint32_t j = rows[r].begin; j < rows[r].end; ++j) {
        const double dx = ps.x[j] - xi, dy = ps.y[j] - yi, r2 = dx * dx + dy * dy;
        bool kept = true;
        if constexpr (fluidOnly) kept = !isSolid(ps.kind[j]);
        // written always, kept only when inside: no branch in the loop
        *nearOut = j;
        nearOut += (r2 < near2) & (j != i) & kept;
        *farOut = j;
        farOut += (r2 >= near2) & (r2 < far2) & kept;
      }
    nearCount = static_cast<std::size_t>(nearOut - nearPart.data());
    farCount = static_cast<std::size_t>(farOut - farPart.data());
  }
  // Each part cut to kMostInPart entries (only a collapsed state has more).
  void cut() noexcept {
    nearCount = std::min(nearCount, kMostInPart);
    farCount = std::min(farCount, kMostInPart);
  }
};

void NeighbourList::build(const Particles& ps, const NeighbourGrid& grid, double nearRadius, double nearSkin,
                          double farRadius, double farSkin, bool withDummies, bool solidPairs) {
  const std::size_t count = grid.activeCount();
  start_.resize(count + 1);
  nearSize_.resize(count);
  nearBelow_.resize(count);
  farBelow_.resize(count);
  near2_ = nearRadius * nearRadius;
  solidPairs_ = solidPairs;
  const Reach reach{.near2 = (nearRadius + nearSkin) * (nearRadius + nearSkin),
                    .far2 = std::max((nearRadius + nearSkin) * (nearRadius + nearSkin),
                                     (farRadius + farSkin) * (farRadius + farSkin)),
                    .withDummies = withDummies,
                    .solidPairs = solidPairs};
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  if (regionUsed_.size() != threads || !buildInRegions(ps, grid, reach)) buildCounted(ps, grid, reach);
}

// The lists of particle i, gathered, written at out (room for them is there) and
// described (the parts' sizes and where their j above i begin).
void NeighbourList::place(std::size_t i, const Gatherer& g, std::uint32_t* out, std::size_t& bandwidth) {
  const auto nearEnd = std::copy(g.nearPart.data(), g.nearPart.data() + g.nearCount, out);
  const auto last = std::copy(g.farPart.data(), g.farPart.data() + g.farCount, nearEnd);
  const auto self = static_cast<std::uint32_t>(i);
  const auto nearBelow = static_cast<std::size_t>(std::lower_bound(out, nearEnd, self) - out);
  const auto farBelow = static_cast<std::size_t>(std::lower_bound(nearEnd, last, self) - nearEnd);
  nearSize_[i] = static_cast<std::uint16_t>(g.nearCount);
  nearBelow_[i] = static_cast<std::uint16_t>(nearBelow);
  farBelow_[i] = static_cast<std::uint16_t>(farBelow);
  if (g.nearCount > nearBelow) bandwidth = std::max<std::size_t>(bandwidth, nearEnd[-1] - self);
  if (g.farCount > farBelow) bandwidth = std::max<std::size_t>(bandwidth, last[-1] - self);
}

// One pass: each thread writes its block of lists into a region of the buffer as large as
// its block's lists were at the last build and a little more; then the regions are closed
// up. False (nothing kept) where a region or a list's part turned out too small.
bool NeighbourList::buildInRegions(const Particles& ps, const NeighbourGrid& grid, const Reach& reach) {
  const std::size_t count = grid.activeCount(), threads = regionUsed_.size();
  std::vector<std::size_t> base(threads + 1, 0);
  for (std::size_t t = 0; t < threads; ++t)
    base[t + 1] = base[t] + regionUsed_[t] + regionUsed_[t] / 64 + kRegionMargin;
  if (base[threads] > std::numeric_limits<std::uint32_t>::max()) return false;
  reserve(base[threads]);
  std::size_t bandwidth = 0;
  bool complete = true, fits = true;
#pragma omp parallel num_threads(static_cast<int>(threads)) reduction(max : bandwidth) reduction(&& : complete, fits)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    fits = nt == threads;
    const std::size_t lo = count * t / threads, hi = fits ? count * (t + 1) / threads : lo;
    Gatherer gather;
    std::size_t used = base[t];
    for (std::size_t i = lo; i < hi && fits; ++i) {
      start_[i] = static_cast<std::uint32_t>(used);
      const bool listed = gather(ps, grid, i, reach);
      complete = complete && listed;
      fits = gather.nearCount <= kMostInPart && gather.farCount <= kMostInPart &&
             used + gather.nearCount + gather.farCount <= base[t + 1];
      if (fits) place(i, gather, entries_.data() + used, bandwidth);
      used += gather.nearCount + gather.farCount;
    }
    regionUsed_[t] = used - base[t];
  }
  if (!fits) return false;
  // Close the regions up, each onto the end of the one before.
  std::size_t end = regionUsed_[0];
  for (std::size_t t = 1; t < threads; ++t) {
    const std::size_t lo = count * t / threads, hi = count * (t + 1) / threads, shift = base[t] - end;
    if (shift > 0) {  // (none where the region before was full to its end)
      std::copy(entries_.data() + base[t], entries_.data() + base[t] + regionUsed_[t], entries_.data() + end);
      for (std::size_t i = lo; i < hi; ++i) start_[i] -= static_cast<std::uint32_t>(shift);
    }
    end += regionUsed_[t];
  }
  start_[count] = static_cast<std::uint32_t>(end);
  bandwidth_ = bandwidth;
  complete_ = complete;
  overflow_ = kNoOverflow;
  return true;
}

// Two passes: the first counts each list's parts, the second writes them where the counts
// put them. The first build takes it, and any build whose lists outgrew the regions;
// a part longer than kMostInPart is cut there and the first such particle recorded.
void NeighbourList::buildCounted(const Particles& ps, const NeighbourGrid& grid, const Reach& reach) {
  const std::size_t count = grid.activeCount();
  const auto n = static_cast<long>(count);
  bool complete = true;
  std::size_t overflow = kNoOverflow;
#pragma omp parallel reduction(&& : complete) reduction(min : overflow)
  {
    Gatherer gather;
#pragma omp for schedule(static)
    for (long il = 0; il < n; ++il) {
      const auto i = static_cast<std::size_t>(il);
      // A particle in the grid without a list of its own may be in others' (a dummy).
      const bool listed = gather(ps, grid, i, reach);
      complete = complete && listed;
      if (gather.nearCount > kMostInPart || gather.farCount > kMostInPart) overflow = std::min(overflow, i);
      gather.cut();
      start_[i + 1] = static_cast<std::uint32_t>(gather.nearCount + gather.farCount);
    }
  }
  start_[0] = 0;
  std::size_t total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    total += start_[i + 1];
    // (4-byte offsets: some 1e8 particles in one run, tens of GB, would pass it)
    if (total > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error("the neighbour lists would hold more than 2^32 entries: too many particles for one run");
    start_[i + 1] = static_cast<std::uint32_t>(total);
  }
  reserve(total);
  std::size_t bandwidth = 0;
  const auto threads = static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  regionUsed_.assign(threads, 0);
#pragma omp parallel num_threads(static_cast<int>(threads)) reduction(max : bandwidth)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t lo = count * t / nt, hi = count * (t + 1) / nt;
    Gatherer gather;
    for (std::size_t i = lo; i < hi; ++i) {
      gather(ps, grid, i, reach);
      gather.cut();
      place(i, gather, entries_.data() + start_[i], bandwidth);
    }
    if (nt == threads) regionUsed_[t] = start_[hi] - start_[lo];
  }
  bandwidth_ = bandwidth;
  complete_ = complete;
  overflow_ = overflow;
}

// Room for `needed` entries: where the buffer is short the old one is let go before the
// new one is taken, with a few per cent more so that later builds seldom grow it again.
void NeighbourList::reserve(std::size_t needed) {
  if (needed > entries_.capacity()) {
    std::vector<std::uint32_t>().swap(entries_);
    entries_.reserve(needed + needed / 32);
  }
  if (entries_.size() < needed) entries_.resize(needed);
}

std::size_t NeighbourList::bytes() const noexcept {
  return (entries_.capacity() + start_.capacity()) * sizeof(std::uint32_t) +
         (nearSize_.capacity() + nearBelow_.capacity() + farBelow_.capacity()) * sizeof(std::uint16_t) +
         regionUsed_.capacity() * sizeof(std::size_t);
}

}  // namespace wcmps
