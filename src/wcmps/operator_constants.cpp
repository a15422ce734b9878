#include "wcmps/operator_constants.hpp"

#include "wcmps/case/case.hpp"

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

}  // namespace wcmps
