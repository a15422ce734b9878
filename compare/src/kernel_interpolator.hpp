// Values of an MPS particle set at arbitrary points, with the solver's own kernel
// W(r, r_e) = (1 - r/r_e)^3 (method eq. 13) and Shepard normalisation:
//   phi(x) = sum_j W_j phi_j / sum_j W_j      over water particles (kinds 0, 3)
// and the water fraction
//   F(x) = min(1, sum_water W_j / max(n0 - sum_solid W_j, n0/10))
// where n0 is the number density a full square lattice of spacing Δl gives at a
// point, averaged over the point's position in the lattice cell (= ∫W dA / Δl²).
// Subtracting the wall and dummy weight makes F ~ 1 in water beside a wall, where
// the solid takes part of the kernel support; at a free surface F falls through
// 0.5 within a few hundredths of a spacing of the last particle row + Δl/2.
#pragma once

#include "method.hpp"
#include "particle_set.hpp"

#include <vtkSmartPointer.h>

class vtkStaticPointLocator;

namespace mpsvof {

// n0 for points (not particles): the mean over positions in the lattice cell of
// sum_j W(|x - x_j|, re) on an infinite square lattice of unit spacing.
[[nodiscard]] double latticeNumberDensity(double reOverSpacing);

// Median distance from a water particle to its nearest neighbour: Δl on a lattice.
[[nodiscard]] double medianNearestNeighbourDistance(const ParticleSet& set);

class KernelInterpolator {
 public:
  KernelInterpolator(const ParticleSet& set, double spacing, double reOverSpacing);
  ~KernelInterpolator();
  KernelInterpolator(const KernelInterpolator&) = delete;
  KernelInterpolator& operator=(const KernelInterpolator&) = delete;

  // inside = within the particles' bounding box grown by r_e, open upward (air).
  [[nodiscard]] PointFields sample(const std::vector<Point2>& points, const SampleRequest& what) const;

  [[nodiscard]] double radius() const noexcept { return re_; }
  [[nodiscard]] double n0() const noexcept { return n0_; }

 private:
  const ParticleSet& set_;
  double re_;
  double n0_;
  double lo_[2], hi_[2];
  vtkSmartPointer<vtkStaticPointLocator> locator_;
};

}  // namespace mpsvof
