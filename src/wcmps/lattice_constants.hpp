// The reference constants of the MPS operators, evaluated on a full, regular
// square lattice of spacing dl (method §2, "as in MPS practice"):
//   n0     = sum_{j != i} W(r_ij, r_e)                              eq. (5)
//   lambda = sum_{j != i} r_ij^2 W(r_ij, r_e) / sum_{j != i} W       eq. (12)
//   slope  = sum_{j != i} -W'(r_ij) r_ij   (the conservative gradient's normalisation)
#pragma once

#include "wcmps/kernel.hpp"

namespace wcmps {

struct LatticeConstants {
  double n0 = 0.0;      // number density of the full lattice
  double lambda = 0.0;  // Laplacian correction, m^2
  double slope = 0.0;   // sum of -W'(r) r over the lattice (dimensionless)
};

[[nodiscard]] LatticeConstants latticeConstants(double spacing, double re, KernelShape shape = KernelShape::Mps);

}  // namespace wcmps
