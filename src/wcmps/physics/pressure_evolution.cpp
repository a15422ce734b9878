#include "wcmps/physics/pressure_evolution.hpp"

#include "wcmps/corrected_divergence.hpp"
#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/pair_sweep.hpp"
#include "wcmps/sweep_options.hpp"

#include <type_traits>
#include <variant>

namespace wcmps {

namespace {
// The divergence's pair weight: the conservative gradient's adjoint -W'/r, or the MPS W / r^2.
// divergence_correction: i's sums with the integrated walls' share added and the walls closed
// as a free-slip wall for the velocity (u, v) (corrected_divergence.hpp).
DivergenceMoments closedMoments(DivergenceMoments m, const std::vector<SolidShare>* solid, std::size_t i, double u,
                                double v) noexcept {
  if (solid) addSolidShare(m, (*solid)[i]);
  closeWalls(m, u, v);
  return m;
}

template <class Weight, class Slope>
double divergenceWeight(Slope, double r2, double inverseRe) noexcept {
  if constexpr (Slope::value) {
    return Weight::slopeOverDistance(r2, inverseRe);
  } else {
    return Weight::inside(r2, inverseRe) / r2;
  }
}
}  // namespace

void evolvePressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                    const PressureEvolutionSettings& s, double dt, const std::vector<double>& pOld, Scratch& scratch,
                    const std::vector<SolidShare>* solid) {
  const auto count = static_cast<long>(list.count());
  const double n0 = k.density.n0, re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double divergenceScale = kDimensions / (s.slopeDivergence ? k.density.slope : n0);
  // M of a full kernel is (1 / divergenceScale) I (corrected_divergence.hpp).
  const double momentFloor = kMinimumMomentFraction / divergenceScale;
  if (s.divergenceCorrection) scratch.inverseMoments.resize(static_cast<std::size_t>(count));
  const double laplacianScale = 2.0 * kDimensions / (k.density.lambda * n0);
  const double rho0 = s.eos.rho0, c0 = s.eos.c0;
  const double bulkModulus = rho0 * c0 * c0;  // K = rho0 c0^2
  const double diffusivity = s.diffusion * 0.5 * re * c0;
  const double gx = s.gravity.x(), gy = s.gravity.y();
  const double sprayDensity = s.sprayFraction * n0;
  const bool relax = s.volumeRelaxation > 0.0;
  // The pressure the divergence term alone would give a particle whose n moved from n0 to n:
  // its rate is -rho0 c0^2 (scale) sum e_ij u_ij.r_ij = rho0 c0^2 (scale) dn/dt.
  const double volumePressure = bulkModulus * divergenceScale;
  // The relaxation time in units of the diffusion's time over the kernel, r_e^2 / nu_p.
  const double inverseRelaxation = relax && diffusivity > 0.0 ? diffusivity / (s.volumeRelaxation * re * re) : 0.0;
  // Each pair once (pair_sweep.hpp): the divergence's pair term is the same seen from j
  // (u_ij.r_ij), the diffusion's is the opposite; each goes to the side that is fluid.
  PairSums& sums = scratch.pairs;
  sums.clear(static_cast<std::size_t>(count));
  sums.clearFlags(static_cast<std::size_t>(count));
  std::vector<PairSum>& rates = sums.sum;  // a: the divergence's sum, b: the diffusion's
  std::vector<std::uint8_t>& nearSurfaces = sums.flag;
  const bool interior = s.diffusionInterior;
  std::vector<DivergenceMoments>& moments = scratch.moments;
  if (s.divergenceCorrection) fillOnAllThreads(moments, static_cast<std::size_t>(count), DivergenceMoments{});
  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto slope, auto weighted, auto corrected) {
    using Weight = decltype(kernel);
    forEachInPairOrder(list, [&, &k = k, inverseRe = inverseRe, re2 = re2, rho0 = rho0, gx = gx, gy = gy](std::size_t i) {
      const Kind* kind = ps.kind.data();
      const std::uint8_t* surface = ps.surface.data();
      const double* u = ps.u.data();
      const double* v = ps.v.data();
      const double* po = pOld.data();
      PairSum* rate = rates.data();
      std::uint8_t* near = nearSurfaces.data();
      const Kind ki = kind[i];
      if (ki == Kind::Storage) return;
      const bool fluidI = ki == Kind::Fluid, solidI = isSolid(ki);
      const bool surfaceI = surface[i] != 0;
      // diffusionInterior: no diffusion in a pair with a free-surface particle (pressure_evolution.hpp).
      const bool diffusesI = !(interior && surfaceI);
      const double ui = u[i], vi = v[i], pi = po[i];
      const double weightI = weighted ? k.weightOf(ki) : 1.0;
      double divergence = 0.0, laplacian = 0.0;
      [[maybe_unused]] std::conditional_t<corrected, DivergenceMoments, std::monostate> mi{};
      bool nearSurface = false;
      forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
        const Kind kj = kind[j];
        if (kj == Kind::Storage) return;
        const bool fluidJ = kj == Kind::Fluid;
        if (!fluidI && !fluidJ) return;
        const double w = Weight::inside(r2, inverseRe);
        const double e = divergenceWeight<Weight>(slope, r2, inverseRe);
        const bool solidJ = isSolid(kj);
        const bool surfaceJ = surface[j] != 0;
        const double uj = u[j], vj = v[j];
        // the diffusion's pair term, p_j - p_i less its hydrostatic part, in a pair of fluid
        // particles that diffuses
        const bool diffuses = fluidI && fluidJ && diffusesI && !(interior && surfaceJ);
        const double difference = diffuses ? po[j] - pi - rho0 * (gx * dx + gy * dy) : 0.0;
        if (fluidI) {
          const double weight = weighted ? k.weightOf(kj) : 1.0;
          const double du = solidJ ? -ui : uj - ui, dv = solidJ ? -vi : vj - vi;
          divergence += (du * dx + dv * dy) * (e * weight);
          laplacian += difference * (w * weight);
          nearSurface = nearSurface || (fluidJ && surfaceJ);
          if constexpr (corrected) accumulate(mi, e * weight, du, dv, dx, dy, solidJ);
        }
        if (fluidJ) {
          const double du = solidI ? -uj : ui - uj, dv = solidI ? -vj : vi - vj;
          PairSum& rj = rate[j];
          rj.a -= (du * dx + dv * dy) * (e * weightI);
          rj.b -= difference * (w * weightI);
          near[j] |= static_cast<std::uint8_t>(fluidI && surfaceI);
          if constexpr (corrected) accumulate(moments[j], e * weightI, du, dv, -dx, -dy, solidI);
        }
      });
      if (!fluidI) return;
      rate[i].a += divergence;
      rate[i].b += laplacian;
      if constexpr (corrected) add(moments[i], mi);
      if (nearSurface || surfaceI) near[i] = 1;
    });
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      if (!ps.isFluid(i)) continue;
      const double ui = ps.u[i], vi = ps.v[i], pi = pOld[i];
      double divergence = rates[i].a;
      const bool nearSurface = nearSurfaces[i] != 0;
      if (solid) divergence -= ui * (*solid)[i].sx + vi * (*solid)[i].sy;
      if (s.divergenceCorrection) {
        InverseMoments& inverse = scratch.inverseMoments[i];
        inverse = {};
        if (nearSurface) {
          const DivergenceMoments m = closedMoments(moments[i], solid, i, ui, vi);
          inverse = flooredInverse(m.mxx, m.mxy, m.myy, momentFloor, divergenceScale);
          divergence = correctedDivergence(m, inverse) / divergenceScale;  // in the sum's units
        }
      }
      double rate = -bulkModulus * divergenceScale * divergence + diffusivity * laplacianScale * rates[i].b;
      if (relax && !nearSurface) rate += (volumePressure * (ps.n[i] - n0) - pi) * inverseRelaxation;
      // Spray (settings.sprayFraction, pressure_evolution.hpp): the atmosphere's pressure.
      ps.p[i] = ps.n[i] < sprayDensity ? 0.0 : s.eos.limitTension(pi + dt * rate);
    }
  }, s.slopeDivergence, k.solidWeight != 1.0, s.divergenceCorrection); });
}

void addCorrectionDivergence(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                             const PressureEvolutionSettings& s, double dt, Scratch& scratch,
                             const std::vector<SolidShare>* solid) {
  const std::vector<double>& ax = scratch.px;
  const std::vector<double>& ay = scratch.py;
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const double divergenceScale = kDimensions / (s.slopeDivergence ? k.density.slope : k.density.n0);
  const double factor = -s.eos.rho0 * s.eos.c0 * s.eos.c0 * dt * dt * divergenceScale;
  // The new pressures go to a copy: a sweep reads its neighbours' old values. Each pair
  // once (pair_sweep.hpp), its term the same seen from either side.
  std::vector<double>& added = scratch.pAdded;
  fillOnAllThreads(added, ps.size(), 0.0);
  // divergence_correction: G of du for the particles evolvePressure corrected (their M^-1 kept).
  std::vector<DivergenceMoments>& moments = scratch.moments;
  if (s.divergenceCorrection) fillOnAllThreads(moments, ps.size(), DivergenceMoments{});
  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto slope, auto weighted, auto corrected) {
    using Weight = decltype(kernel);
    forEachInPairOrder(list, [&, &k = k, inverseRe = inverseRe, re2 = re2](std::size_t i) {
      const Kind ki = ps.kind[i];
      if (ki == Kind::Storage) return;
      const bool fluidI = ki == Kind::Fluid;
      const double axi = fluidI ? ax[i] : 0.0, ayi = fluidI ? ay[i] : 0.0;
      double divergence = 0.0;
      forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
        const Kind kj = ps.kind[j];
        if (kj == Kind::Storage) return;
        const bool fluidJ = kj == Kind::Fluid;
        if (!fluidI && !fluidJ) return;
        const double e = divergenceWeight<Weight>(slope, r2, inverseRe);
        // du of a particle the correction does not move is 0.
        const double axj = fluidJ ? ax[j] : 0.0, ayj = fluidJ ? ay[j] : 0.0;
        const double du = axj - axi, dv = ayj - ayi;
        const double ei = weighted ? e * k.weightOf(kj) : e, ej = weighted ? e * k.weightOf(ki) : e;
        if (fluidI) divergence += (du * dx + dv * dy) * ei;
        if (fluidJ) added[j] += (du * dx + dv * dy) * ej;
        if constexpr (corrected) {
          // M^-1 is evolvePressure's: G and the walls' e r alone.
          if (fluidI) accumulate<false>(moments[i], ei, du, dv, dx, dy, isSolid(kj));
          if (fluidJ) accumulate<false>(moments[j], ej, -du, -dv, -dx, -dy, isSolid(ki));
        }
      });
      if (fluidI) added[i] += divergence;
    });
  }, s.slopeDivergence, k.solidWeight != 1.0, s.divergenceCorrection); });
  const auto all = static_cast<long>(ps.size());
#pragma omp parallel for schedule(static)
  for (long il = 0; il < all; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    double divergence = added[i];
    if (solid) divergence -= ax[i] * (*solid)[i].sx + ay[i] * (*solid)[i].sy;
    if (s.divergenceCorrection && i < scratch.inverseMoments.size() && scratch.inverseMoments[i].xx != 0.0) {
      const DivergenceMoments m = closedMoments(moments[i], solid, i, ax[i], ay[i]);
      divergence = correctedDivergence(m, scratch.inverseMoments[i]) / divergenceScale;
    }
    ps.p[i] = s.eos.limitTension(ps.p[i] + factor * divergence);
  }
}

}  // namespace wcmps
