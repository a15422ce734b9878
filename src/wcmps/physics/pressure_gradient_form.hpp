// The forms of the pressure gradient, method eq. (9) and its variants
// (mpsCases/README.md, "The pressure gradient"). A physics choice the case names: the
// case includes this, not the other way round.
#pragma once

namespace wcmps {

enum class PressureGradientForm {
  Minimum,     // Koshizuka & Oka: phi_i replaced by min_j phi_j, always repulsive
  Difference,  // plain eq. (9)
  Symmetric,   // p_i + p_j in place of p_j - p_i: pairwise antisymmetric, conserves momentum
  Conservative,  // p_i + p_j with the kernel's slope -W'(r) for W/r: conserves energy too
};

}  // namespace wcmps
