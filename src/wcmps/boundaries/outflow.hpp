// Outflow by particle recycling, method §4, both of the paper's variants.
//  - Free (the improved variant): no outlet particles; a fluid particle that
//    crosses the outlet plane x_out (or falls below sink_y, a falling nappe) goes
//    back to storage, so the water leaves as the downstream hydraulics let it.
//  - Depth (the original variant): an outlet wall at x_out with its dummy layers;
//    fluid particles next to it that rise above the prescribed depth go back to
//    storage, which holds the outlet depth at the prescribed value.
#pragma once

#include "wcmps/boundaries/open_boundary_spec.hpp"
#include "wcmps/boundaries/storage_pool.hpp"
#include "wcmps/wall_spec.hpp"

namespace wcmps {

// The outlet wall of the depth variant (from the bed to `top`), for the particle generator.
[[nodiscard]] WallSpec outletWall(const OutletSpec& spec, double top);

class Outflow {
 public:
  Outflow(const OutletSpec& spec, double spacing);
  // Returns how many particles left.
  long apply(Particles& ps, std::size_t activeCount, StoragePool& pool);

 private:
  OutletSpec spec_;
  double spacing_;
};

}  // namespace wcmps
