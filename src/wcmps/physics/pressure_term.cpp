#include "wcmps/physics/pressure_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
#include "wcmps/pair_sweep.hpp"
#include "wcmps/physics/free_surface.hpp"
#include "wcmps/sweep_options.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wcmps {

namespace {
// det of the normalised moment matrix below which the correction is not applied: a
// particle whose neighbours lie nearly on one line (a corner of a block still has about 0.25).
constexpr double kMinCorrectionDeterminant = 0.05;

// The kinematic mirror's stopping term takes a particle nearer the wall line than this (in
// spacings) at this distance: the first row stands about 0.5 dl off it.
constexpr double kNearestStop = 0.25;

// A particle's volume over the lattice's V0 at pressure p (particle_volume = "compressed"):
// rho = rho0 + p / c0^2, the density c0 stands for, at fixed mass.
[[nodiscard]] double volumeAt(double p, double compressibility) noexcept { return 1.0 / (1.0 + p * compressibility); }

// The pressure acceleration the mirror extends, -grad p / rho0 (wall_mirror, pressure_settings.hpp).
// nearest: the least wall distance the stopping term below is taken at.
[[nodiscard]] std::pair<double, double> mirrorAcceleration(const PressureSettings& s, const SolidShare& w, double apx,
                                                           double apy, double u, double v, double nearest) noexcept {
  const double gx = s.mirrorGravityX, gy = s.mirrorGravityY;
  if (s.mirror == WallMirror::Acceleration) return {apx, apy};
  if (s.mirror == WallMirror::Gravity || !w.nearWall()) return {-gx, -gy};
  // Along n, what the wall asks of a particle beside it: a . n = -kappa u_t^2, to follow its
  // offset curve, and u_n^2 / 2d more while it closes in at u_n, to stop before the wall line;
  // a_p . n = a . n - g . n. Where the solid is concave its offset curves fold (a corner's
  // bisector) and a particle there does not follow them: kappa = 0.
  const double nx = w.nx, ny = w.ny, un = u * nx + v * ny;
  const double ut2 = std::max(u * u + v * v - un * un, 0.0);
  const double stop = un < 0.0 ? un * un / (2.0 * std::max(static_cast<double>(w.distance), nearest)) : 0.0;
  const double normal = stop - std::max(static_cast<double>(w.curvature), 0.0) * ut2 - (gx * nx + gy * ny);
  const double along = apx * nx + apy * ny;
  return {apx + (normal - along) * nx, apy + (normal - along) * ny};
}
}  // namespace

double numberDensityAndPressure(Particles& ps, const NeighbourList& list, const OperatorConstants& k,
                                const EquationOfState& eos, const PressureSettings& s, const std::vector<SolidShare>* solid) {
  const double beta = s.beta, asymmetry = s.surfaceAsymmetry;
  const auto count = static_cast<long>(list.count());
  const double asymmetry2 = asymmetry * asymmetry * k.spacing * k.spacing;
  const double n0 = k.density.n0, re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  // The particles that carry n: every kind with a list but the dummies.
  auto carriesN = [](Kind kind) { return kind == Kind::Fluid || kind == Kind::Wall || kind == Kind::InflowFixed || kind == Kind::InflowBuffer; };
  std::vector<double> mx, my;  // sum W r_ij (surface_asymmetry)
  if (asymmetry > 0.0) {
    mx.assign(static_cast<std::size_t>(count), 0.0);
    my.assign(static_cast<std::size_t>(count), 0.0);
  }
  double maxError = 0.0;
  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto weighted, auto asymmetric) {
    using Weight = decltype(kernel);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il)
      if (carriesN(ps.kind[static_cast<std::size_t>(il)])) ps.n[static_cast<std::size_t>(il)] = 0.0;
    // Each pair once (pair_sweep.hpp): W_ij to both, r_ij to i and -r_ij to j.
    forEachInPairOrder(list, [&, &k = k, inverseRe = inverseRe, re2 = re2](std::size_t i) {
      const Kind ki = ps.kind[i];
      const bool own = carriesN(ki);
      double n = 0.0, sx = 0.0, sy = 0.0;
      forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
        const double w = Weight::inside(r2, inverseRe);
        const Kind kj = ps.kind[j];
        double wi = w, wj = w;  // i's share of the pair and j's
        if constexpr (weighted) {
          wi *= k.weightOf(kj);
          wj *= k.weightOf(ki);
        }
        n += wi;
        if constexpr (asymmetric) {
          sx += wi * dx;
          sy += wi * dy;
        }
        if (carriesN(kj)) {
          ps.n[j] += wj;
          if constexpr (asymmetric) {
            mx[j] -= wj * dx;
            my[j] -= wj * dy;
          }
        }
      });
      if (!own) return;
      ps.n[i] += n;
      if constexpr (asymmetric) {
        mx[i] += sx;
        my[i] += sy;
      }
    });
    double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      const Kind ki = ps.kind[i];
      if (!carriesN(ki)) continue;
      double n = ps.n[i], sx = 0.0, sy = 0.0;
      if constexpr (asymmetric) {
        sx = mx[i];
        sy = my[i];
      }
      if (solid && ki != Kind::Wall) {
        const SolidShare& w = (*solid)[i];
        n += w.n;
        if constexpr (asymmetric) {
          sx += w.mx;
          sy += w.my;
        }
      }
      ps.n[i] = n;
      bool surface = isFreeSurface(n, n0, beta);
      if constexpr (asymmetric) surface = surface && sx * sx + sy * sy > asymmetry2 * n * n;
      ps.surface[i] = surface ? 1 : 0;
      const double p = surface ? 0.0 : eos.pressure(n, n0);
      // Buffer particles keep their prescribed hydrostatic pressure unless they are
      // compressed past it: a kinematic buffer particle that runs into slower fluid at
      // the surface (both p = 0 there) would otherwise close in to half a spacing and
      // fire the fluid particle off (measured in the channel: 2.6 m/s at t = 1.48 s).
      ps.p[i] = ki == Kind::InflowBuffer ? std::max(ps.p[i], p) : p;
      if (ki == Kind::Fluid && !surface) largest = std::max(largest, std::abs(n / n0 - 1.0));
    }
    maxError = largest;
  }, k.solidWeight != 1.0, asymmetry > 0.0); });
  return maxError;
}

void pressureAcceleration(const Particles& ps, const NeighbourList& list, const OperatorConstants& k, double rho0,
                          const PressureSettings& s, Scratch& scratch, const std::vector<SolidShare>* solid) {
  const PressureGradientForm form = s.form;
  const auto count = static_cast<long>(list.count());
  const double re = k.reDensity, re2 = re * re, inverseRe = 1.0 / re;
  const bool conservativeForm = form == PressureGradientForm::Conservative;
  const double epsilon = s.tensileCorrection, compressibility = s.volumeCompressibility;
  // compressed: each particle's volume once, not once a pair (a division).
  std::vector<double>& volume = scratch.volume;
  if (compressibility > 0.0) {
    volume.resize(ps.size());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < static_cast<long>(ps.size()); ++i) {
      const auto ii = static_cast<std::size_t>(i);
      volume[ii] = volumeAt(ps.p[ii], compressibility);
    }
  }
  const double scale = -kDimensions / ((conservativeForm ? k.density.slope : k.density.n0) * rho0);
  // a, b: sum (p_j - pRef_i) e_ij r_ij (and the artificial pressure's); c, d, and px for
  // the third: sum e r_ij r_ij^T (the corrective matrix's inverse); py: p^ (form = "min").
  PairSums& sums = scratch.pairs;
  sums.clear(static_cast<std::size_t>(count));
  std::vector<PairSum>& gradients = sums.sum;
  std::vector<double>& myys = scratch.px;
  std::vector<double>& pMins = scratch.py;
  // divergence_correction: A_i = (S / d) x the corrected divergence's scaled inverse, which
  // evolvePressure left for the particles it corrected (xx = 0: A = I).
  const bool anisotropic = s.anisotropyCorrected && conservativeForm && scratch.inverseMoments.size() >= static_cast<std::size_t>(count);
  const double fullMoment = k.density.slope / kDimensions;
  auto anisotropyOf = [&, fullMoment](std::size_t i) {
    const InverseMoments& m = scratch.inverseMoments[i];
    return m.xx == 0.0 ? InverseMoments{1.0, 0.0, 1.0} : InverseMoments{m.xx * fullMoment, m.xy * fullMoment, m.yy * fullMoment};
  };
  // The matrix sweep's instantiation carries both the corrective matrix and the corrected pairs
  // (the loader allows one of them), so that the plain sweep has neither's test in its loop.
  if (s.corrected || anisotropic) fillOnAllThreads(myys, static_cast<std::size_t>(count), 0.0);

  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto matrix, auto conservative, auto weighted, auto normalOnly, auto solidPressure, auto tensile, auto compressed) {
    using Weight = decltype(kernel);
    const double inverseWeightAtSpacing = 1.0 / Weight::inside(k.spacing * k.spacing, inverseRe);
    // Whether j's pressure counts in i's gradient: every particle in the lists but, unless
    // they carry a pressure, dummies.
    constexpr bool dummiesCount = decltype(solidPressure)::value;
    auto counts = [](Kind kind) { return dummiesCount || kind != Kind::Dummy; };
    if (form == PressureGradientForm::Minimum) {
#pragma omp parallel for schedule(static)
      for (long il = 0; il < count; ++il) pMins[static_cast<std::size_t>(il)] = ps.p[static_cast<std::size_t>(il)];
      forEachInPairOrder(list, [&, re2 = re2](std::size_t i) {
        const Kind ki = ps.kind[i];
        const bool fluidI = ki == Kind::Fluid;
        double pMin = pMins[i];
        forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double, double, double) {
          const Kind kj = ps.kind[j];
          if (fluidI && counts(kj)) pMin = std::min(pMin, ps.p[j]);
          if (kj == Kind::Fluid && counts(ki)) pMins[j] = std::min(pMins[j], ps.p[i]);
        });
        pMins[i] = pMin;
      });
    }
    // sum (p_j - pRef) e_ij: pRef = p^ (min), p_i (difference) or -p_i (symmetric).
    auto pRefOf = [&](std::size_t i) {
      return form == PressureGradientForm::Minimum ? pMins[i] : form == PressureGradientForm::Difference ? ps.p[i] : -ps.p[i];
    };
    // Each pair once (pair_sweep.hpp): the pair's weight is the same from both sides but
    // for the other one's kind and volume, r_ji = -r_ij.
    forEachInPairOrder(list, [&, &k = k, inverseRe = inverseRe, re2 = re2, inverseWeightAtSpacing = inverseWeightAtSpacing,
                              epsilon = epsilon, volumes = volume.data(), anisotropic = anisotropic](std::size_t i) {
      const Kind ki = ps.kind[i];
      if (ki == Kind::Storage || !counts(ki)) return;  // fluid particles always count
      const bool fluidI = ki == Kind::Fluid, solidI = isSolid(ki);
      const double pi = ps.p[i];
      const double pRefI = fluidI ? pRefOf(i) : 0.0;
      const double ri = std::max(-pi, 0.0);  // R_i / epsilon of the artificial pressure (tensile)
      [[maybe_unused]] InverseMoments ai{};
      if constexpr (matrix) {
        if (anisotropic && fluidI) ai = anisotropyOf(i);
      }
      double gx = 0.0, gy = 0.0, mxx = 0.0, mxy = 0.0, myy = 0.0;
      forEachPairFrom(ps, list, i, re2, [&](std::size_t j, double dx, double dy, double r2) {
        const Kind kj = ps.kind[j];
        const bool fluidJ = kj == Kind::Fluid;
        const bool toI = fluidI && counts(kj), toJ = fluidJ && counts(ki);
        if (!toI && !toJ) return;
        double e;
        if constexpr (conservative) {
          e = Weight::slopeOverDistance(r2, inverseRe);
        } else {
          e = Weight::inside(r2, inverseRe) / r2;
        }
        const double pj = ps.p[j];
        // divergence_correction: a fluid pair's (A_i p_i + A_j p_j) r in place of (p_i + p_j) r.
        [[maybe_unused]] bool pairCorrected = false;
        [[maybe_unused]] double cx = 0.0, cy = 0.0;
        if constexpr (matrix) {
          pairCorrected = anisotropic && fluidI && fluidJ;
          if (pairCorrected) {
            const InverseMoments aj = anisotropyOf(j);
            cx = pi * (ai.xx * dx + ai.xy * dy) + pj * (aj.xx * dx + aj.xy * dy);
            cy = pi * (ai.xy * dx + ai.yy * dy) + pj * (aj.xy * dx + aj.yy * dy);
          }
        }
        // The artificial pressure, (R_i + R_j) f_ij^4, R = epsilon max(-p, 0), f = W(r_ij) / W(dl)
        // (Monaghan's (2000) exponent): repulsive, and felt only by a pair closer than about
        // dl (f^4 falls off fast beyond it). A pair with neither under tension has none.
        double artificial = 0.0;
        if constexpr (tensile) {
          const double rj = std::max(-pj, 0.0);
          if (ri > 0.0 || rj > 0.0) {
            const double f = Weight::inside(r2, inverseRe) * inverseWeightAtSpacing, f2 = f * f;
            artificial = epsilon * (ri + rj) * f2 * f2;
          }
        }
        if (toI) {
          double ei = e;
          if constexpr (weighted) ei *= k.weightOf(kj);
          if constexpr (compressed) ei *= volumes[j];
          double rx = dx, ry = dy;
          if constexpr (normalOnly) {
            if (isSolid(kj)) {
              // Only the part of r_ij along the wall's normal: a smooth wall exerts no
              // tangential pressure force (pressure_term.hpp).
              const double nx = ps.nx[j], ny = ps.ny[j], along = dx * nx + dy * ny;
              rx = along * nx;
              ry = along * ny;
            }
          }
          if (matrix && pairCorrected) {
            gx += (cx + artificial * rx) * ei;
            gy += (cy + artificial * ry) * ei;
          } else {
            const double force = (pj - pRefI + artificial) * ei;
            gx += force * rx;
            gy += force * ry;
          }
          if constexpr (matrix) {
            mxx += ei * rx * rx;
            mxy += ei * rx * ry;
            myy += ei * ry * ry;
          }
        }
        if (toJ) {
          double ej = e;
          if constexpr (weighted) ej *= k.weightOf(ki);
          if constexpr (compressed) ej *= volumes[i];
          double rx = -dx, ry = -dy;
          if constexpr (normalOnly) {
            if (solidI) {
              const double nx = ps.nx[i], ny = ps.ny[i], along = rx * nx + ry * ny;
              rx = along * nx;
              ry = along * ny;
            }
          }
          PairSum& gj = gradients[j];
          if (matrix && pairCorrected) {
            gj.a -= (cx - artificial * rx) * ej;
            gj.b -= (cy - artificial * ry) * ej;
          } else {
            const double force = (pi - pRefOf(j) + artificial) * ej;
            gj.a += force * rx;
            gj.b += force * ry;
          }
          if constexpr (matrix) {
            gj.c += ej * rx * rx;
            gj.d += ej * rx * ry;
            myys[j] += ej * ry * ry;
          }
        }
      });
      if (!fluidI) return;
      PairSum& gi = gradients[i];
      gi.a += gx;
      gi.b += gy;
      if constexpr (matrix) {
        gi.c += mxx;
        gi.d += mxy;
        myys[i] += myy;
      }
    });
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      if (!ps.isFluid(i)) continue;
      const double pi = ps.p[i], pRef = pRefOf(i);
      const PairSum& sum = gradients[i];
      double gx = sum.a, gy = sum.b, mxx = sum.c, mxy = sum.d, myy = matrix ? myys[i] : 0.0;
      if (solid) {
        // The solid at the mirror pressure p_i - rho0 a_m,i . r, at the particle's own volume.
        const SolidShare& w = (*solid)[i];
        const double vi = compressed ? volume[i] : 1.0;
        const auto [apx, apy] = mirrorAcceleration(s, w, ps.apx[i], ps.apy[i], ps.u[i], ps.v[i], kNearestStop * k.spacing);
        gx += vi * ((pi - pRef) * w.sx - rho0 * (w.mxx * apx + w.mxy * apy));
        gy += vi * ((pi - pRef) * w.sy - rho0 * (w.mxy * apx + w.myy * apy));
        if constexpr (matrix) {
          mxx += vi * w.mxx;
          mxy += vi * w.mxy;
          myy += vi * w.myy;
        }
      }
      // compressed: the particle's own volume over V0 (its mass is fixed: 1 / rho_i over 1 / rho0).
      const double own = compressed ? volume[i] : 1.0;
      scratch.px[i] = own * scale * gx;
      scratch.py[i] = own * scale * gy;
      if constexpr (matrix) {
        if (anisotropic) continue;
        // A = (d / norm) sum e r r^T is I on the full lattice; where it is far from
        // invertible (a splash, a lone particle) the plain form stands.
        const double a = -scale * rho0, axx = a * mxx, axy = a * mxy, ayy = a * myy;
        const double det = axx * ayy - axy * axy;
        if (det > kMinCorrectionDeterminant) {
          scratch.px[i] = own * scale * (ayy * gx - axy * gy) / det;
          scratch.py[i] = own * scale * (axx * gy - axy * gx) / det;
        }
      }
    }
  }, s.corrected || anisotropic, conservativeForm, k.solidWeight != 1.0, s.wallNormalOnly, s.dummyPressure, epsilon > 0.0, compressibility > 0.0); });
}

}  // namespace wcmps
