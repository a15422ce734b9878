#include "wcmps/physics/pressure_term.hpp"

#include "wcmps/kernel.hpp"
#include "wcmps/operators.hpp"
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
  double maxError = 0.0;
  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto weighted, auto asymmetric) {
    using Weight = decltype(kernel);
    double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      const Kind ki = ps.kind[i];
      if (ki != Kind::Fluid && ki != Kind::Wall && ki != Kind::InflowFixed && ki != Kind::InflowBuffer) continue;
      double n = 0.0, mx = 0.0, my = 0.0;
      // init-captures for clang (sweep_options.hpp)
      list.forEachWithin(ps, i, re2, [&, &k = k, inverseRe = inverseRe](std::size_t j, double dx, double dy, double r2) {
        double w = Weight::inside(r2, inverseRe);
        if constexpr (weighted) w *= k.weightOf(ps.kind[j]);
        n += w;
        if constexpr (asymmetric) {
          mx += w * dx;
          my += w * dy;
        }
      });
      if (solid && ki != Kind::Wall) {
        const SolidShare& w = (*solid)[i];
        n += w.n;
        if constexpr (asymmetric) {
          mx += w.mx;
          my += w.my;
        }
      }
      ps.n[i] = n;
      bool surface = isFreeSurface(n, n0, beta);
      if constexpr (asymmetric) surface = surface && mx * mx + my * my > asymmetry2 * n * n;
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

  withKernel(k.shape, [&](auto kernel) { withOptions([&](auto correct, auto conservative, auto weighted, auto normalOnly, auto solidPressure, auto tensile, auto compressed) {
    using Weight = decltype(kernel);
    const double inverseWeightAtSpacing = 1.0 / Weight::inside(k.spacing * k.spacing, inverseRe);
#pragma omp parallel for schedule(static)
    for (long il = 0; il < count; ++il) {
      const auto i = static_cast<std::size_t>(il);
      if (!ps.isFluid(i)) continue;
      const double pi = ps.p[i];
      const double ri = std::max(-pi, 0.0);  // R_i / epsilon of the artificial pressure (tensile)
      double pMin = pi;
      double s1x = 0.0, s1y = 0.0, s0x = 0.0, s0y = 0.0;
      double t1x = 0.0, t1y = 0.0, t0x = 0.0, t0y = 0.0;  // the artificial pressure's sums (tensile)
      double mxx = 0.0, mxy = 0.0, myy = 0.0;  // sum e r_ij r_ij^T (the corrective matrix's inverse)
      // init-captures for clang (sweep_options.hpp)
      list.forEachWithin(ps, i, re2, [&, &k = k, inverseRe = inverseRe, inverseWeightAtSpacing = inverseWeightAtSpacing, volumes = volume.data()](std::size_t j, double dx, double dy, double r2) {
        if constexpr (!solidPressure) {
          if (ps.kind[j] == Kind::Dummy) return;
        }
        double e;
        if constexpr (conservative) {
          e = Weight::slopeOverDistance(r2, inverseRe);
        } else {
          e = Weight::inside(r2, inverseRe) / r2;
        }
        if constexpr (weighted) e *= k.weightOf(ps.kind[j]);
        if constexpr (compressed) e *= volumes[j];
        if constexpr (normalOnly) {
          if (ps.kind[j] == Kind::Wall || ps.kind[j] == Kind::Dummy) {
            // Only the part of r_ij along the wall's normal: a smooth wall exerts no
            // tangential pressure force (pressure_term.hpp).
            const double nx = ps.nx[j], ny = ps.ny[j], along = dx * nx + dy * ny;
            dx = along * nx;
            dy = along * ny;
          }
        }
        const double pj = ps.p[j];
        s1x += pj * dx * e;
        s1y += pj * dy * e;
        s0x += dx * e;
        s0y += dy * e;
        if constexpr (correct) {
          mxx += e * dx * dx;
          mxy += e * dx * dy;
          myy += e * dy * dy;
        }
        pMin = std::min(pMin, pj);
        if constexpr (tensile) {
          // A pair with neither particle under tension adds nothing the sums are read for
          // (t0 counts only times R_i): skipped, which saves its weight.
          if (ri > 0.0 || pj < 0.0) {
            // f^4, f = W(r_ij) / W(dl): Monaghan's (2000) exponent.
            const double f = Weight::inside(r2, inverseRe) * inverseWeightAtSpacing, f2 = f * f, f4e = f2 * f2 * e;
            const double rj = std::max(-pj, 0.0);
            t1x += rj * dx * f4e;
            t1y += rj * dy * f4e;
            t0x += dx * f4e;
            t0y += dy * f4e;
          }
        }
      });
      // sum (p_j - pRef) e_ij: pRef = p^ (min), p_i (difference) or -p_i (symmetric).
      const double pRef = form == PressureGradientForm::Minimum      ? pMin
                          : form == PressureGradientForm::Difference ? pi
                                                                     : -pi;
      double gx = s1x - pRef * s0x, gy = s1y - pRef * s0y;
      if (solid) {
        // The solid at the mirror pressure p_i - rho0 a_m,i . r, at the particle's own volume.
        const SolidShare& w = (*solid)[i];
        const double vi = compressed ? volume[i] : 1.0;
        const auto [apx, apy] = mirrorAcceleration(s, w, ps.apx[i], ps.apy[i], ps.u[i], ps.v[i], kNearestStop * k.spacing);
        gx += vi * ((pi - pRef) * w.sx - rho0 * (w.mxx * apx + w.mxy * apy));
        gy += vi * ((pi - pRef) * w.sy - rho0 * (w.mxy * apx + w.myy * apy));
        if constexpr (correct) {
          mxx += vi * w.mxx;
          mxy += vi * w.mxy;
          myy += vi * w.myy;
        }
      }
      if constexpr (tensile) {
        // (R_i + R_j) f_ij^4, R = epsilon max(-p, 0): repulsive, and felt only by a pair
        // closer than about dl (f^4 falls off fast beyond it).
        gx += epsilon * (t1x + ri * t0x);
        gy += epsilon * (t1y + ri * t0y);
      }
      // compressed: the particle's own volume over V0 (its mass is fixed: 1 / rho_i over 1 / rho0).
      const double own = compressed ? volume[i] : 1.0;
      scratch.px[i] = own * scale * gx;
      scratch.py[i] = own * scale * gy;
      if constexpr (correct) {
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
  }, s.corrected, conservativeForm, k.solidWeight != 1.0, s.wallNormalOnly, s.dummyPressure, epsilon > 0.0, compressibility > 0.0); });
}

}  // namespace wcmps
