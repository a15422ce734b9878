// The two ogee scenes of method §5, Table 1, shared by the geometry tests.
#pragma once

#include "wcmps/geometry/wes_ogee.hpp"

namespace wcmps::geometry::test {

// Model 1: 45 degree chute, H_d = 0.05 m, H_p = 0.075 m, L_u = L_d = 0.25 m.
inline WesOgeeSpec ogee45() { return {0.05, 0.075, 45.0, 0.25, 0.25}; }
// Model 2: 60 degree chute, H_d = 0.051 m, H_p = 0.38 m, L_u = 0.60 m, L_d = 1.00 m.
inline WesOgeeSpec ogee60() { return {0.051, 0.38, 60.0, 0.60, 1.00}; }
// Its lean variant (mpsCases/ogee60_H100_lean.toml): P = 0.20 m, L_d = 0.70 m.
inline WesOgeeSpec ogee60Lean() {
  WesOgeeSpec p = ogee60();
  p.upstreamHeight = 0.20;
  p.downstreamLength = 0.70;
  return p;
}

}  // namespace wcmps::geometry::test
