#include "wcmps/physics/viscous_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/sps.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wcmps {

// Both sweeps are symmetric sweeps over the half lists (sweep_context.hpp): a pair
// is evaluated once and its terms go to both particles, each to the fluid ones
// only. The velocity-gradient term (u_j - u_i)(x_j - x_i) W/r^2 is the same seen
// from either particle; the Laplacian term nu_ij (u_j - u_i) W changes sign.
//
// The loops work on thread-local copies of every pointer and constant (a context
// struct copied inside the parallel region), so that the stores of the sums cannot
// make the compiler reload them.
namespace {

inline bool solid(Kind k) noexcept { return k == Kind::Wall || k == Kind::Dummy; }

struct GradientTerm {
  double xx, xy, yx, yy;
};

// The velocity-gradient sweep: the four sums of (9) in gxx .. gyy.
struct GradientSweep {
  const double *x, *y, *u, *v;
  const Kind* kind;
  double *gxx, *gxy, *gyx, *gyy;
  double re2, invRe;

  // (du dx, du dy, dv dx, dv dy) W / r^2 of the pair (i, j), zero beyond re.
  [[nodiscard]] GradientTerm term(std::size_t i, std::uint32_t j) const noexcept {
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double r2 = dx * dx + dy * dy;
    const double s = 1.0 - sqrtPure(r2) * invRe;
    const double f = whereLess(r2, re2, s * s * s / r2);
    const double du = (u[j] - u[i]) * f, dv = (v[j] - v[i]) * f;
    return {du * dx, du * dy, dv * dx, dv * dy};
  }
  void addTo(std::uint32_t j, const GradientTerm& g) const noexcept {
    gxx[j] += g.xx;
    gxy[j] += g.xy;
    gyx[j] += g.yx;
    gyy[j] += g.yy;
  }
};

double effectiveViscosity(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                          const ViscositySettings& s, Scratch& scratch) {
  const std::size_t n = grid.activeCount();
  double nuMax = s.molecular;
  if (!s.sps) {
    for (std::size_t i = 0; i < n; ++i)
      if (ps.kind[i] == Kind::Fluid) scratch.nuEff[i] = s.molecular;
    return nuMax;
  }
  const double re = k.reDensity;
  const bool innerOnly = grid.innerListsServe(re) && !storageInCells(ps, grid);
  const NeighbourLists& L = innerOnly ? grid.lists() : listsFor(ps, grid, re);
  // The sums live in the scratch arrays the viscous sweep fills afterwards.
  const GradientSweep sweep{ps.x.data(),       ps.y.data(),       ps.u.data(),       ps.v.data(),
                            ps.kind.data(),    scratch.ax.data(), scratch.ay.data(), scratch.px.data(),
                            scratch.py.data(), re * re,           1.0 / re};
  const std::uint16_t* countOf = innerOnly ? L.inner.data() : L.count.data();
  const std::uint32_t* offsetOf = L.offset.data();
  const std::uint32_t* indexOf = L.index.data();
  double* nuEffOf = scratch.nuEff.data();
  const double scale = kDimensions / k.density.n0, molecular = s.molecular, cs = s.smagorinsky, dl = k.spacing;
  const std::size_t maxDelta = L.maxDelta;
#pragma omp parallel reduction(max : nuMax)
  {
    const GradientSweep w = sweep;
    const std::uint16_t* counts = countOf;
    const std::uint32_t* offsets = offsetOf;
    const std::uint32_t* lists = indexOf;
    double* nuEff = nuEffOf;
    const SweepRange r = sweepRange(n, maxDelta);
    for (std::size_t i = r.begin; i < r.end; ++i) w.gxx[i] = w.gxy[i] = w.gyx[i] = w.gyy[i] = 0.0;
    // Terms from the pairs of lower particles (other threads) reaching into the range.
    for (std::size_t i = r.scanFrom; i < r.begin; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        if (j < r.begin || j >= r.end || w.kind[j] != Kind::Fluid) continue;
        w.addTo(j, w.term(i, j));
      }
    }
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      const bool fluid = w.kind[i] == Kind::Fluid;
      double sxx = w.gxx[i], sxy = w.gxy[i], syx = w.gyx[i], syy = w.gyy[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        const bool toJ = j < r.end && w.kind[j] == Kind::Fluid;
        if (!fluid && !toJ) continue;
        const GradientTerm g = w.term(i, j);
        if (fluid) sxx += g.xx, sxy += g.xy, syx += g.yx, syy += g.yy;
        if (toJ) w.addTo(j, g);
      }
      if (!fluid) continue;
      // This particle has all its terms: the lower pairs' came first.
      const VelocityGradient g{scale * sxx, scale * sxy, scale * syx, scale * syy};
      const double nu = molecular + smagorinskyViscosity(g, cs, dl);
      nuEff[i] = nu;
      nuMax = std::max(nuMax, nu);
    }
  }
  return nuMax;
}

// The Laplacian sweep: fluid/inflow partners' sums in fx, fy, wall/dummy ones in
// wx, wy; with the wall law the nearest wall particle within 1.5 dl (smallest r^2,
// the lower index on a tie: the first in index order).
struct LaplacianSweep {
  const double *x, *y, *u, *v, *nu;
  const Kind* kind;
  double *fx, *fy, *wx, *wy;
  double* nearR2;
  std::uint32_t* nearJ;
  double re2, invRe;

  struct Pair {
    double wk, r2;
  };
  [[nodiscard]] Pair pair(std::size_t i, std::uint32_t j) const noexcept {
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double r2 = dx * dx + dy * dy;
    const double s = 1.0 - sqrtPure(r2) * invRe;
    return {whereLess(r2, re2, s * s * s), r2};
  }
  void offerWall(std::size_t f, std::uint32_t w, double r2) const noexcept {
    if (r2 < nearR2[f] || (r2 == nearR2[f] && w < nearJ[f])) nearR2[f] = r2, nearJ[f] = w;
  }
  // Term to fluid particle j of the pair (i, j), i < j: (u_i - u_j) nu_ij W.
  template <bool WallLaw>
  void addToJ(std::size_t i, std::uint32_t j, const Pair& p) const noexcept {
    const Kind ki = kind[i];
    const double nuij = ki == Kind::Fluid ? 0.5 * (nu[i] + nu[j]) : nu[j];
    const double w = nuij * p.wk;
    const double tx = (u[i] - u[j]) * w, ty = (v[i] - v[j]) * w;
    if (solid(ki)) {
      wx[j] += tx;
      wy[j] += ty;
      if constexpr (WallLaw) {
        if (ki == Kind::Wall && p.r2 < re2) offerWall(j, static_cast<std::uint32_t>(i), p.r2);
      }
    } else {
      fx[j] += tx;
      fy[j] += ty;
    }
  }
};

template <bool WallLaw>
void viscous(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k, const ViscositySettings& s,
             Scratch& scratch) {
  const std::size_t n = grid.activeCount();
  const double re = k.reLaplacian, dl = k.spacing;
  const NeighbourLists& L = listsFor(ps, grid, re);
  if constexpr (WallLaw) {
    if (scratch.nearR2.size() < n) scratch.nearR2.resize(n), scratch.nearJ.resize(n);
  }
  const LaplacianSweep sweep{ps.x.data(),       ps.y.data(),       ps.u.data(),       ps.v.data(),
                             scratch.nuEff.data(), ps.kind.data(),  scratch.ax.data(), scratch.ay.data(),
                             scratch.px.data(), scratch.py.data(), scratch.nearR2.data(), scratch.nearJ.data(),
                             re * re,           1.0 / re};
  const std::uint16_t* countOf = L.count.data();
  const std::uint32_t* offsetOf = L.offset.data();
  const std::uint32_t* indexOf = L.index.data();
  const float* normalX = ps.nx.data();
  const float* normalY = ps.ny.data();
  const double scale = 2.0 * kDimensions / (k.laplacian.lambda * k.laplacian.n0);
  const double limitR2 = 2.25 * dl * dl;  // (1.5 dl)^2
  const std::size_t maxDelta = L.maxDelta;
  constexpr auto noWall = std::numeric_limits<std::uint32_t>::max();
#pragma omp parallel
  {
    const LaplacianSweep w = sweep;
    const std::uint16_t* counts = countOf;
    const std::uint32_t* offsets = offsetOf;
    const std::uint32_t* lists = indexOf;
    const SweepRange r = sweepRange(n, maxDelta);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      w.fx[i] = w.fy[i] = w.wx[i] = w.wy[i] = 0.0;
      if constexpr (WallLaw) w.nearR2[i] = limitR2, w.nearJ[i] = noWall;
    }
    for (std::size_t i = r.scanFrom; i < r.begin; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        if (j < r.begin || j >= r.end || w.kind[j] != Kind::Fluid) continue;
        w.template addToJ<WallLaw>(i, j, w.pair(i, j));
      }
    }
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      const bool fluid = w.kind[i] == Kind::Fluid;
      const double ui = w.u[i], vi = w.v[i], nui = w.nu[i];
      double sfx = w.fx[i], sfy = w.fy[i], swx = w.wx[i], swy = w.wy[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        const Kind kj = w.kind[j];
        const bool toJ = j < r.end && kj == Kind::Fluid;
        if (!fluid && !toJ) continue;
        const LaplacianSweep::Pair p = w.pair(i, j);
        if (fluid && toJ) {
          // Fluid pair: one weight, opposite terms.
          const double wij = 0.5 * (nui + w.nu[j]) * p.wk;
          sfx += (w.u[j] - ui) * wij;
          sfy += (w.v[j] - vi) * wij;
          w.fx[j] += (ui - w.u[j]) * wij;
          w.fy[j] += (vi - w.v[j]) * wij;
          continue;
        }
        if (fluid) {
          const double nuij = kj == Kind::Fluid ? 0.5 * (nui + w.nu[j]) : nui;
          const double wij = nuij * p.wk;
          const double tx = (w.u[j] - ui) * wij, ty = (w.v[j] - vi) * wij;
          if (solid(kj)) {
            swx += tx, swy += ty;
            if constexpr (WallLaw) {
              if (kj == Kind::Wall && p.r2 < w.re2) w.offerWall(i, j, p.r2);
            }
          } else {
            sfx += tx, sfy += ty;
          }
        } else {
          w.template addToJ<WallLaw>(i, j, p);
        }
      }
      w.fx[i] = sfx, w.fy[i] = sfy, w.wx[i] = swx, w.wy[i] = swy;
      if (!fluid) continue;
      // All terms of i are in: the acceleration, with the wall law where it applies.
      double ax = scale * (sfx + swx), ay = scale * (sfy + swy);
      if constexpr (WallLaw) {
        const std::uint32_t nw = w.nearJ[i];
        if (nw != noWall) {
          const double nx = normalX[nw], ny = normalY[nw];
          const double y = (w.x[i] - w.x[nw]) * nx + (w.y[i] - w.y[nw]) * ny;
          if (y > 0.0 && y < 1.5 * dl) {
            const double tx = -ny, ty = nx;
            const double ut = ui * tx + vi * ty;
            const double uTau = frictionVelocity(std::abs(ut), y, s.molecular, s.wallLaw);
            const double shear = -std::copysign(uTau * uTau / dl, ut);
            ax = scale * sfx + shear * tx;
            ay = scale * sfy + shear * ty;
          }
        }
      }
      w.fx[i] = ax;  // ax, ay: the viscous acceleration
      w.fy[i] = ay;
    }
  }
}

}  // namespace

double computeEffectiveViscosity(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                                 const ViscositySettings& s, Scratch& scratch) {
  return effectiveViscosity(ps, grid, k, s, scratch);
}

void viscousAcceleration(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                         const ViscositySettings& s, Scratch& scratch) {
  if (s.wallLaw.enabled) viscous<true>(ps, grid, k, s, scratch);
  else viscous<false>(ps, grid, k, s, scratch);
}

}  // namespace wcmps
