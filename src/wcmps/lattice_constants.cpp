#include "wcmps/lattice_constants.hpp"

#include "wcmps/kernel.hpp"

#include <cmath>

namespace wcmps {

LatticeConstants latticeConstants(double spacing, double re, KernelShape shape) {
  const int reach = static_cast<int>(std::ceil(re / spacing)) + 1;
  double sumW = 0.0, sumR2W = 0.0, sumSlope = 0.0;
  for (int a = -reach; a <= reach; ++a) {
    for (int b = -reach; b <= reach; ++b) {
      if (a == 0 && b == 0) continue;
      const double r2 = spacing * spacing * (a * a + b * b);
      const double r = std::sqrt(r2), w = kernelWeight(shape, r, re);
      sumW += w;
      sumR2W += r2 * w;
      sumSlope += kernelSlope(shape, r, re) * r;
    }
  }
  return {sumW, sumW > 0.0 ? sumR2W / sumW : 0.0, sumSlope};
}

}  // namespace wcmps
