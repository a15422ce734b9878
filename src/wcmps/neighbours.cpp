#include "wcmps/neighbours.hpp"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace wcmps {

NeighbourGrid::NeighbourGrid(const Box& domain, double cellSize)
    : domain_(domain), cellSize_(cellSize), inverseCell_(1.0 / cellSize) {
  if (!(cellSize > 0.0)) throw std::invalid_argument("cell size must be positive");
  const Vec2 extent = domain.max - domain.min;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cellSize)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cellSize)));
  if (static_cast<double>(nx_) * ny_ > 2.0e8) throw std::invalid_argument("neighbour grid too large");
  // One offset per cell, one for the storage bucket past the grid, one end.
  cellStart_.assign(static_cast<std::size_t>(nx_) * ny_ + 2, 0);
}

void NeighbourGrid::update(Particles& ps) {
  const std::size_t count = ps.size();
  const std::size_t cells = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  const auto storageCell = static_cast<std::uint32_t>(cells);  // one bucket past the grid
  // Work space in the lists' buffer: a gather buffer of 8 bytes per particle, the
  // permutation and each particle's cell.
  std::vector<std::uint32_t>& work = lists_.index;
  lists_.built = false;  // the order changes
  if (work.size() < 4 * count) work.resize(4 * count);
  void* gather = work.data();
  std::uint32_t* order = work.data() + 2 * count;
  std::uint32_t* cellOf = work.data() + 3 * count;
  // Counts in cellStart_[c + 1], then the running sum turns them into starts.
  std::uint32_t* start = cellStart_.data();
  std::fill(cellStart_.begin(), cellStart_.end(), 0u);
  const double* xs = ps.x.data();
  const double* ys = ps.y.data();
  const Kind* kinds = ps.kind.data();
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t c = kinds[i] == Kind::Storage
                                ? storageCell
                                : static_cast<std::uint32_t>(cellY(ys[i]) * nx_ + cellX(xs[i]));
    cellOf[i] = c;
    ++start[c + 1];
  }
  for (std::size_t c = 1; c <= cells + 1; ++c) start[c] += start[c - 1];
  activeCount_ = start[cells];
  // Stable scatter: start[c] walks through cell c, ending at the start of c + 1.
  for (std::size_t i = 0; i < count; ++i) order[start[cellOf[i]]++] = static_cast<std::uint32_t>(i);
  // Shift back: start[c] is again the first slot of cell c.
  for (std::size_t c = cells + 1; c > 0; --c) start[c] = start[c - 1];
  start[0] = 0;
  ps.permute(order, gather);
  slack_ = 0.0;
}

std::size_t NeighbourGrid::bytes() const noexcept { return cellStart_.capacity() * sizeof(std::uint32_t) + lists_.bytes(); }

namespace {

// Candidates [b, e) of a particle at (xi, yi) that takes sums: those with
// r2 < r2max are appended, in order, to inner[] (r2 < inner2) or outer[].
// Branch-free: each candidate is written and the cursor moves when it is in. Every
// slot up to e - b past the cursors must be writable.
template <bool CheckStorage>
inline void appendCandidates(const double* xs, const double* ys, const Kind* kinds, std::uint32_t b, std::uint32_t e,
                             double xi, double yi, double r2max, double inner2, std::uint32_t* inner, std::size_t& nInner,
                             std::uint32_t* outer, std::size_t& nOuter) {
  std::size_t ni = nInner, no = nOuter;
  std::uint32_t j = b;
#if defined(__SSE2__)
  if constexpr (!CheckStorage) {
    const __m128d x = _mm_set1_pd(xi), y = _mm_set1_pd(yi), rr = _mm_set1_pd(r2max), ii = _mm_set1_pd(inner2);
    for (; j + 2 <= e; j += 2) {
      const __m128d dx = _mm_sub_pd(_mm_loadu_pd(xs + j), x), dy = _mm_sub_pd(_mm_loadu_pd(ys + j), y);
      const __m128d r2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
      const int in = _mm_movemask_pd(_mm_cmplt_pd(r2, rr));
      const int near = _mm_movemask_pd(_mm_cmplt_pd(r2, ii));
      const int a = in & near, o = in & ~near;
      inner[ni] = j;
      ni += static_cast<std::size_t>(a & 1);
      inner[ni] = j + 1;
      ni += static_cast<std::size_t>(a >> 1);
      outer[no] = j;
      no += static_cast<std::size_t>(o & 1);
      outer[no] = j + 1;
      no += static_cast<std::size_t>(o >> 1);
    }
  }
#endif
  for (; j < e; ++j) {
    const double dx = xs[j] - xi, dy = ys[j] - yi;
    const double r2 = dx * dx + dy * dy;
    const bool in = r2 < r2max && (!CheckStorage || kinds[j] != Kind::Storage);
    const bool near = r2 < inner2;
    inner[ni] = j;
    ni += (in && near) ? 1 : 0;
    outer[no] = j;
    no += (in && !near) ? 1 : 0;
  }
  nInner = ni;
  nOuter = no;
}

// The same for a particle that takes no sums (dummy, inflow buffer): only partners
// that take sums.
inline void appendTakers(const double* xs, const double* ys, const Kind* kinds, unsigned takers, std::uint32_t b,
                         std::uint32_t e, double xi, double yi, double r2max, double inner2, std::uint32_t* inner,
                         std::size_t& nInner, std::uint32_t* outer, std::size_t& nOuter) {
  for (std::uint32_t j = b; j < e; ++j) {
    const double dx = xs[j] - xi, dy = ys[j] - yi;
    const double r2 = dx * dx + dy * dy;
    if (!(r2 < r2max) || !(takers & kindBit(kinds[j]))) continue;
    if (r2 < inner2) inner[nInner++] = j;
    else outer[nOuter++] = j;
  }
}

}  // namespace

void NeighbourGrid::buildLists(const Particles& ps, double radius, double innerRadius, unsigned kinds) const {
  const auto storageByte = static_cast<unsigned char>(Kind::Storage);
  const bool storage = activeCount_ > 0 && std::memchr(ps.kind.data(), storageByte, activeCount_) != nullptr;
  if (storage) buildListsWith<true>(ps, radius, innerRadius, kinds);
  else buildListsWith<false>(ps, radius, innerRadius, kinds);
}

template <bool CheckStorage>
void NeighbourGrid::buildListsWith(const Particles& ps, double radius, double innerRadius, unsigned kinds) const {
  NeighbourLists& L = lists_;
  const std::size_t n = activeCount_;
  L.built = false;
  L.pressurePairs = false;
  L.offset.resize(n);
  L.count.resize(n);
  L.inner.resize(n);
  const int threads = std::max(1, omp_get_max_threads());
  const auto t0 = static_cast<std::size_t>(threads);
  if (L.outer.size() < t0) L.outer.resize(t0);
  if (L.needed.size() < t0) L.needed.resize(t0);
  if (L.regionSize == 0) L.regionSize = (n / t0 + 1) * 16 + 1024;
  const double r2max = radius * radius, inner2 = innerRadius * innerRadius;
  const double* xs = ps.x.data();
  const double* ys = ps.y.data();
  const Kind* kindOf = ps.kind.data();
  const unsigned takers = kinds & ~kindBit(Kind::Storage);
  bool tooLong = false;
  std::size_t maxDelta = 0;
  for (;;) {
    if (L.index.size() < L.regionSize * t0) L.index.resize(L.regionSize * t0);
    bool overflow = false;
    maxDelta = 0;
#pragma omp parallel num_threads(threads) reduction(|| : overflow, tooLong) reduction(max : maxDelta)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      const auto teams = static_cast<std::size_t>(omp_get_num_threads());
      const std::size_t begin = n * t / teams, end = n * (t + 1) / teams;
      std::uint32_t* index = L.index.data();
      std::vector<std::uint32_t>& outer = L.outer[t];
      const std::size_t regionStart = t * L.regionSize, limit = regionStart + L.regionSize;
      std::size_t pos = regionStart;  // end of the lists stored so far
      std::size_t needed = 0;         // entries of the lists that did not fit
      for (std::size_t i = begin; i < end; ++i) {
        L.offset[i] = static_cast<std::uint32_t>(std::min(pos, limit));
        L.count[i] = L.inner[i] = 0;
        const Kind ki = kindOf[i];
        if (ki == Kind::Storage) continue;
        const bool takes = (takers & kindBit(ki)) != 0;
        const double xi = xs[i], yi = ys[i];
        std::size_t nInner = 0, nOuter = 0;
        bool fits = !overflow;
        const auto self = static_cast<std::uint32_t>(i);
        // Partners j > i: the rows from i's own up, each range clipped past i.
        forEachRange(
            xi, yi, radius,
            [&](std::uint32_t b, std::uint32_t e) {
              if (b <= self) b = self + 1;
              if (b >= e) return;
              const std::size_t span = e - b;
              if (outer.size() < nOuter + span) outer.resize(2 * (nOuter + span));
              if (pos + nInner + span > limit) {
                fits = false;  // out of room: count into the scratch only, for the retry's size
                needed += nInner;
                nInner = 0;
              }
              std::uint32_t* in = fits ? index + pos : outer.data() + nOuter;
              if (takes)
                appendCandidates<CheckStorage>(xs, ys, kindOf, b, e, xi, yi, r2max, inner2, in, nInner, outer.data(), nOuter);
              else
                appendTakers(xs, ys, kindOf, takers, b, e, xi, yi, r2max, inner2, in, nInner, outer.data(), nOuter);
              if (!fits) {  // keep only the count
                needed += nInner;
                nInner = 0;
              }
            },
            self + 1);
        if (!fits) {
          overflow = true;
          needed += nOuter;
          continue;
        }
        std::memcpy(index + pos + nInner, outer.data(), nOuter * sizeof(std::uint32_t));
        if (nInner + nOuter >= 0xffff) tooLong = true;
        std::uint32_t last = self;
        if (nInner > 0) last = std::max(last, index[pos + nInner - 1]);
        if (nOuter > 0) last = std::max(last, outer[nOuter - 1]);
        maxDelta = std::max<std::size_t>(maxDelta, last - self);
        L.count[i] = static_cast<std::uint16_t>(std::min<std::size_t>(nInner + nOuter, 0xffff));
        L.inner[i] = static_cast<std::uint16_t>(std::min<std::size_t>(nInner, 0xffff));
        pos += nInner + nOuter;
      }
      L.needed[t] = pos - regionStart + needed;
    }
    if (!overflow) break;
    std::size_t most = 0;
    for (std::size_t t = 0; t < t0; ++t) most = std::max(most, L.needed[t]);
    L.regionSize = most + most / 16 + 1024;
  }
  if (tooLong) throw std::runtime_error("neighbour lists: more than 65534 partners of one particle (particles piled up)");
  L.radius = radius;
  L.innerRadius = innerRadius;
  L.slackAtBuild = slack_;
  L.maxDelta = maxDelta;
  L.built = true;
}

template void NeighbourGrid::buildListsWith<true>(const Particles&, double, double, unsigned) const;
template void NeighbourGrid::buildListsWith<false>(const Particles&, double, double, unsigned) const;

std::size_t NeighbourLists::bytes() const noexcept {
  std::size_t b = offset.capacity() * sizeof(std::uint32_t) + (count.capacity() + inner.capacity()) * sizeof(std::uint16_t) +
                  index.capacity() * sizeof(std::uint32_t);
  for (const auto& o : outer) b += o.capacity() * sizeof(std::uint32_t);
  return b;
}



}  // namespace wcmps
