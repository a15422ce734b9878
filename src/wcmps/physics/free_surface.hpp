// Free-surface detection, method eq. (22): a particle is on the free surface when
// n*_i <= beta n0 (beta in (0, 1), typically 0.80-0.99); its pressure is zero.
#pragma once

namespace wcmps {

[[nodiscard]] constexpr bool isFreeSurface(double n, double n0, double beta) noexcept { return n <= beta * n0; }

}  // namespace wcmps
