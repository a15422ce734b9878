// The weight functions of the particle sums, as functions of r over the support radius r_e.
//   MPS weight, method eq. (13) (Shakibaeinia & Jin 2010):
//     W(r, r_e) = (1 - r/r_e)^3  for 0 <= r < r_e,  0 otherwise.
//   [project] Wendland C2 (Wendland 1995; the 2-D form of Dehnen & Aly 2012), q = r/r_e:
//     W = (1 - q)^4 (1 + 4 q),  -W'(r) = 20 q (1 - q)^3 / r_e.
// Why a second weight: the MPS weight's slope is -3/r_e at r = 0, so the conservative
// gradient's pair weight -W'/r grows without bound as two particles close in and a kernel
// reaching 3 spacings and more turns unstable with it (measured on the ogee crest). The
// Wendland weight is smooth at r = 0 (-W'/r = 20 (1 - q)^3 / r_e^2) and has no pairing
// instability at any reach, so its support can be widened to the 3-4 spacings with which
// wide-kernel particle codes resolve a curved bed.
// The amplitude of either weight is irrelevant: the MPS operators divide by the lattice
// constants (n0, lambda, slope: lattice_constants.hpp) of the same weight.
#pragma once

#include <cmath>
#include <type_traits>

namespace wcmps {

enum class KernelShape { Mps, Wendland };

struct MpsWeight {
  [[nodiscard]] static constexpr double at(double r, double re) noexcept {
    if (r >= re || r < 0.0) return 0.0;
    const double s = 1.0 - r / re;
    return s * s * s;
  }
  // For a pair already known to lie inside r_e, from r^2 and 1/r_e: the sweeps' form.
  [[nodiscard]] static double inside(double r2, double inverseRe) noexcept {
    const double s = 1.0 - std::sqrt(r2) * inverseRe;
    return s * s * s;
  }
  // -dW/dr inside r_e.
  [[nodiscard]] static double slope(double r, double inverseRe) noexcept {
    const double s = 1.0 - r * inverseRe;
    return 3.0 * s * s * inverseRe;
  }
  // -W'(r) / r inside r_e, from r^2: the conservative gradient's pair weight.
  [[nodiscard]] static double slopeOverDistance(double r2, double inverseRe) noexcept {
    const double r = std::sqrt(r2);
    return slope(r, inverseRe) / r;
  }
};

struct WendlandWeight {
  [[nodiscard]] static constexpr double at(double r, double re) noexcept {
    if (r >= re || r < 0.0) return 0.0;
    const double q = r / re, s = 1.0 - q, s2 = s * s;
    return s2 * s2 * (1.0 + 4.0 * q);
  }
  [[nodiscard]] static double inside(double r2, double inverseRe) noexcept {
    const double q = std::sqrt(r2) * inverseRe, s = 1.0 - q, s2 = s * s;
    return s2 * s2 * (1.0 + 4.0 * q);
  }
  [[nodiscard]] static double slope(double r, double inverseRe) noexcept {
    const double q = r * inverseRe, s = 1.0 - q;
    return 20.0 * q * s * s * s * inverseRe;
  }
  [[nodiscard]] static double slopeOverDistance(double r2, double inverseRe) noexcept {
    const double s = 1.0 - std::sqrt(r2) * inverseRe;
    return 20.0 * s * s * s * inverseRe * inverseRe;
  }
};

// Calls body(MpsWeight{}) or body(WendlandWeight{}): a sweep written once, its weight a
// compile-time choice inside (as withOptions, sweep_options.hpp).
template <class Body>
void withKernel(KernelShape shape, Body&& body) {
  if (shape == KernelShape::Wendland) body(WendlandWeight{});
  else body(MpsWeight{});
}

// The MPS weight under the names the rest of the code has always used.
[[nodiscard]] constexpr double kernelWeight(double r, double re) noexcept { return MpsWeight::at(r, re); }
[[nodiscard]] inline double kernelWeightInside(double r2, double inverseRe) noexcept { return MpsWeight::inside(r2, inverseRe); }
[[nodiscard]] inline double kernelSlopeInside(double r, double inverseRe) noexcept { return MpsWeight::slope(r, inverseRe); }
[[nodiscard]] inline double kernelSlopeOverDistance(double r2, double inverseRe) noexcept {
  return MpsWeight::slopeOverDistance(r2, inverseRe);
}

// The weight of either shape at r (0 outside r_e): for set-up and reference sums.
[[nodiscard]] inline double kernelWeight(KernelShape shape, double r, double re) noexcept {
  return shape == KernelShape::Wendland ? WendlandWeight::at(r, re) : MpsWeight::at(r, re);
}
[[nodiscard]] inline double kernelSlope(KernelShape shape, double r, double re) noexcept {
  if (r >= re || r < 0.0) return 0.0;
  return shape == KernelShape::Wendland ? WendlandWeight::slope(r, 1.0 / re) : MpsWeight::slope(r, 1.0 / re);
}

}  // namespace wcmps
