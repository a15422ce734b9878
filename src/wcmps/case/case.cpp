#include "wcmps/case/case.hpp"

#include "wcmps/boundaries/open_boundaries.hpp"

#include <cmath>

namespace wcmps {

OperatorConstants operatorConstants(const CaseConfig& c) {
  OperatorConstants k;
  k.spacing = c.spacing;
  k.reDensity = c.reDensityMetres();
  k.reLaplacian = c.reLaplacianMetres();
  k.shape = c.kernel;
  k.density = latticeConstants(c.spacing, k.reDensity, k.shape);
  k.laplacian = latticeConstants(c.spacing, k.reLaplacian, k.shape);
  k.solidWeight = 1.0 / c.wallSubdivision;
  return k;
}

OpenBoundaries::OpenBoundaries(const CaseConfig& c)
    : OpenBoundaries(c.inlet, c.outlet, c.spacing, c.density, std::abs(c.gravity.y()), c.storageParticles) {}

}  // namespace wcmps
