// Free-surface detection, method eq. (22): a particle is on the free surface when
// n*_i <= beta n0 (beta in (0, 1), typically 0.80-0.99); its pressure is zero.
// [project] `[mps] surface_asymmetry = a` (> 0) adds a second test in the spirit of
// Khayyer et al. 2009 and Tsukamoto et al. 2011: the particle must also see its
// neighbours (wall and dummy particles included) off to one side,
// |sum_j W_ij (r_j - r_i)| > a dl sum_j W_ij, so that a row thinned next to a wall,
// which has water or wall all round it, is not taken for the surface. (Computed in
// numberDensityAndPressure, pressure_term.cpp.)
#pragma once

namespace wcmps {

[[nodiscard]] constexpr bool isFreeSurface(double n, double n0, double beta) noexcept { return n <= beta * n0; }

}  // namespace wcmps
