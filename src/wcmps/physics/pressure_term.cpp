#include "wcmps/physics/pressure_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/physics/free_surface.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace wcmps {

// Both sweeps are symmetric sweeps over the half lists (sweep_context.hpp): a pair
// is evaluated once and its terms go to both particles. The number-density term W
// is the same seen from either particle. Of the pressure-gradient terms,
// (p_i + p_j) e_ij (symmetric form) changes sign, (p_j - p_i) e_ij (difference
// form) does not, and the minimum form's sums p_j e_ij and e_ij change sign
// (e_ij = (r_j - r_i) W / r^2). After the number density, each list is narrowed in
// place to the pairs the pressure gradient takes (within r_e at r*, no dummy
// particle, at least one fluid particle).
namespace {

inline bool takesDensity(Kind k) noexcept { return k == Kind::Fluid || k == Kind::Wall || k == Kind::InflowFixed; }

// Thread-local copies of every pointer and constant (copied inside the parallel
// region), so that the stores of the sums cannot make the compiler reload them.
struct DensitySweep {
  const double *x, *y;
  const Kind* kind;
  double* n;
  double re2, invRe;
  [[nodiscard]] double weight(std::size_t i, std::uint32_t j) const noexcept {
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double r2 = dx * dx + dy * dy;
    const double s = 1.0 - sqrtPure(r2) * invRe;
    return whereLess(r2, re2, s * s * s);
  }
};

double densityAndPressure(Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                          const EquationOfState& eos, double beta) {
  const std::size_t n = grid.activeCount();
  const double n0 = k.density.n0, re = k.reDensity;
  listsFor(ps, grid, re);
  NeighbourLists& L = grid.lists();
  const DensitySweep sweep{ps.x.data(), ps.y.data(), ps.kind.data(), ps.n.data(), re * re, 1.0 / re};
  double* pressureOf = ps.p.data();
  std::uint8_t* surfaceOf = ps.surface.data();
  std::uint16_t* countOf = L.count.data();
  std::uint16_t* innerOf = L.inner.data();
  const std::uint32_t* offsetOf = L.offset.data();
  std::uint32_t* indexOf = L.index.data();
  const std::size_t maxDelta = L.maxDelta;
  double maxError = 0.0;
#pragma omp parallel reduction(max : maxError)
  {
    const DensitySweep w = sweep;
    const EquationOfState state = eos;
    double* pressures = pressureOf;
    std::uint8_t* surfaces = surfaceOf;
    std::uint16_t* counts = countOf;
    const std::uint32_t* offsets = offsetOf;
    std::uint32_t* lists = indexOf;
    const SweepRange r = sweepRange(n, maxDelta);
    for (std::size_t i = r.begin; i < r.end; ++i)
      if (takesDensity(w.kind[i])) w.n[i] = 0.0;
    for (std::size_t i = r.scanFrom; i < r.begin; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        if (j < r.begin || j >= r.end || !takesDensity(w.kind[j])) continue;
        w.n[j] += w.weight(i, j);
      }
    }
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      const bool mine = takesDensity(w.kind[i]);
      double sum = mine ? w.n[i] : 0.0;
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        const double wij = w.weight(i, j);
        sum += wij;  // i's own sum (unused when i takes none)
        if (j < r.end && takesDensity(w.kind[j])) w.n[j] += wij;
      }
      if (!mine) continue;
      // All terms of i are in: pressure from the EOS (20), free surface (22).
      w.n[i] = sum;
      const bool surface = isFreeSurface(sum, n0, beta);
      surfaces[i] = surface ? 1 : 0;
      pressures[i] = surface ? 0.0 : state.pressure(sum, n0);
      if (w.kind[i] == Kind::Fluid && !surface) maxError = std::max(maxError, std::abs(sum / n0 - 1.0));
    }
    // Other threads may still read these lists (their scans above): narrow after all.
#pragma omp barrier
    for (std::size_t i = r.begin; i < r.end; ++i) {
      std::uint32_t* index = lists + offsets[i];
      const Kind ki = w.kind[i];
      std::size_t kept = 0;
      if (ki != Kind::Dummy) {
        const double xi = w.x[i], yi = w.y[i];
        for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
          const std::uint32_t j = index[e];
          const Kind kj = w.kind[j];
          const double dx = w.x[j] - xi, dy = w.y[j] - yi;
          const bool keep = dx * dx + dy * dy < w.re2 && kj != Kind::Dummy && (ki == Kind::Fluid || kj == Kind::Fluid);
          index[kept] = j;
          kept += keep ? 1 : 0;
        }
      }
      counts[i] = static_cast<std::uint16_t>(kept);
      innerOf[i] = static_cast<std::uint16_t>(kept);
    }
  }
  grid.listsNarrowedToPressurePairs(re);
  return maxError;
}

// The pressure-gradient terms of a pair: e_ij = (r_j - r_i) W / r^2, zero beyond re
// or when either particle carries no pressure (a dummy particle).
struct PressureTerm {
  double ex, ey;
  bool in;  // the pair counts (for the minimum form's min p_j)
};

template <PressureGradientForm Form>
struct GradientSweep {
  const double *x, *y, *p;
  const Kind* kind;
  double *sx, *sy;         // the gradient's sum (minimum form: sum p_j e_ij)
  double *ox, *oy, *pMin;  // minimum form: sum e_ij, min p_j
  double re2, invRe;

  [[nodiscard]] PressureTerm term(std::size_t i, std::uint32_t j) const noexcept {
    const double dx = x[j] - x[i], dy = y[j] - y[i];
    const double r2 = dx * dx + dy * dy;
    const double s = 1.0 - sqrtPure(r2) * invRe;
    const bool in = r2 < re2 && kind[i] != Kind::Dummy && kind[j] != Kind::Dummy;
    const double e = whereLess(r2, in ? re2 : 0.0, s * s * s / r2);
    return {dx * e, dy * e, in};
  }
  // Term to fluid particle j of the pair (i, j), i < j: e_ji = -e_ij.
  void addToJ(std::size_t i, std::uint32_t j, const PressureTerm& t) const noexcept {
    const double pi = p[i], pj = p[j];
    if constexpr (Form == PressureGradientForm::Symmetric) {
      sx[j] -= (pi + pj) * t.ex;
      sy[j] -= (pi + pj) * t.ey;
    } else if constexpr (Form == PressureGradientForm::Difference) {
      sx[j] += (pj - pi) * t.ex;
      sy[j] += (pj - pi) * t.ey;
    } else {
      sx[j] -= pi * t.ex;
      sy[j] -= pi * t.ey;
      ox[j] -= t.ex;
      oy[j] -= t.ey;
      if (t.in && pi < pMin[j]) pMin[j] = pi;
    }
  }
};

template <PressureGradientForm Form>
void pressureGradient(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k, double rho0,
                      Scratch& scratch) {
  const std::size_t n = grid.activeCount();
  const double re = k.reDensity;
  const double scale = -kDimensions / (k.density.n0 * rho0);
  if (!grid.pressureListsServe(re) || storageInCells(ps, grid)) grid.buildLists(ps, re, re, kSumKinds);
  const NeighbourLists& L = grid.lists();
  constexpr bool minimum = Form == PressureGradientForm::Minimum;
  if constexpr (minimum) {
    if (scratch.s0x.size() < n) scratch.s0x.resize(n), scratch.s0y.resize(n), scratch.pMin.resize(n);
  }
  const GradientSweep<Form> sweep{ps.x.data(),        ps.y.data(),        ps.p.data(),         ps.kind.data(),
                                  scratch.px.data(),  scratch.py.data(),  scratch.s0x.data(),  scratch.s0y.data(),
                                  scratch.pMin.data(), re * re,           1.0 / re};
  const std::uint16_t* countOf = L.count.data();
  const std::uint32_t* offsetOf = L.offset.data();
  const std::uint32_t* indexOf = L.index.data();
  const std::size_t maxDelta = L.maxDelta;
#pragma omp parallel
  {
    const GradientSweep<Form> w = sweep;
    const std::uint16_t* counts = countOf;
    const std::uint32_t* offsets = offsetOf;
    const std::uint32_t* lists = indexOf;
    const SweepRange r = sweepRange(n, maxDelta);
    for (std::size_t i = r.begin; i < r.end; ++i) {
      w.sx[i] = w.sy[i] = 0.0;
      if constexpr (minimum) w.ox[i] = w.oy[i] = 0.0, w.pMin[i] = w.p[i];
    }
    for (std::size_t i = r.scanFrom; i < r.begin; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        if (j < r.begin || j >= r.end || w.kind[j] != Kind::Fluid) continue;
        w.addToJ(i, j, w.term(i, j));
      }
    }
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const std::uint32_t* index = lists + offsets[i];
      const bool fluid = w.kind[i] == Kind::Fluid;
      const double pi = w.p[i];
      double s1x = w.sx[i], s1y = w.sy[i];
      double s0x = 0.0, s0y = 0.0, pMin = pi;
      if constexpr (minimum) s0x = w.ox[i], s0y = w.oy[i], pMin = w.pMin[i];
      for (std::size_t e = 0, c = counts[i]; e < c; ++e) {
        const std::uint32_t j = index[e];
        const bool toJ = j < r.end && w.kind[j] == Kind::Fluid;
        if (!fluid && !toJ) continue;
        const PressureTerm t = w.term(i, j);
        if (fluid) {
          const double pj = w.p[j];
          if constexpr (Form == PressureGradientForm::Symmetric) {
            s1x += (pi + pj) * t.ex;
            s1y += (pi + pj) * t.ey;
          } else if constexpr (Form == PressureGradientForm::Difference) {
            s1x += (pj - pi) * t.ex;
            s1y += (pj - pi) * t.ey;
          } else {
            s1x += pj * t.ex;
            s1y += pj * t.ey;
            s0x += t.ex;
            s0y += t.ey;
            if (t.in && pj < pMin) pMin = pj;
          }
        }
        if (toJ) w.addToJ(i, j, t);
      }
      if (!fluid) continue;
      // All terms of i are in: (9), with p^_i = min (Koshizuka & Oka) in the minimum form.
      if constexpr (minimum) {
        w.sx[i] = scale * (s1x - pMin * s0x);
        w.sy[i] = scale * (s1y - pMin * s0y);
      } else {
        w.sx[i] = scale * s1x;
        w.sy[i] = scale * s1y;
      }
    }
  }
}

}  // namespace

double numberDensityAndPressure(Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k,
                                const EquationOfState& eos, double beta) {
  return densityAndPressure(ps, grid, k, eos, beta);
}

void pressureAcceleration(const Particles& ps, const NeighbourGrid& grid, const OperatorConstants& k, double rho0,
                          PressureGradientForm form, Scratch& scratch) {
  switch (form) {
    case PressureGradientForm::Minimum:
      return pressureGradient<PressureGradientForm::Minimum>(ps, grid, k, rho0, scratch);
    case PressureGradientForm::Difference:
      return pressureGradient<PressureGradientForm::Difference>(ps, grid, k, rho0, scratch);
    case PressureGradientForm::Symmetric:
      return pressureGradient<PressureGradientForm::Symmetric>(ps, grid, k, rho0, scratch);
  }
}

}  // namespace wcmps
