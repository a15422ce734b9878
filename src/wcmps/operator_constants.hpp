// The constants every particle sweep of a time step uses: the radii, n0 and lambda of
// the operators (method §2, eq. (12)) on the initial lattice, and the weight of a solid
// particle; operatorConstants() (case/case.hpp) makes them from a case.
#pragma once

#include "wcmps/lattice_constants.hpp"
#include "wcmps/particles.hpp"

namespace wcmps {

struct OperatorConstants {
  double spacing = 0.0;
  double reDensity = 0.0;    // m, number density / gradient / divergence
  double reLaplacian = 0.0;  // m
  LatticeConstants density;    // n0 at reDensity
  LatticeConstants laplacian;  // n0 and lambda at reLaplacian
  double solidWeight = 1.0;    // weight of a wall or dummy particle: 1 / [mps] wall_subdivision
  KernelShape shape = KernelShape::Mps;  // the weight of every sum (kernel.hpp)
  [[nodiscard]] double weightOf(Kind kind) const noexcept {
    return isSolid(kind) ? solidWeight : 1.0;
  }
};

}  // namespace wcmps
