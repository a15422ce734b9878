// Coarse blockMesh specs of the three method §5 scenes (and a coarsened lean one) for the tests: a few thousand cells
// each, so blockMesh and checkMesh take seconds. The top of the domain is about 3 H_d
// above the ogee crests (the upstream level is 0.75 to 1.5 H_d above them) and 0.5 m
// above the hump's crest (the upstream level is 0.147 m above it at most).
#pragma once

#include "ogee_cases.hpp"
#include "wcmps/geometry/block_mesh_dict.hpp"
#include "wcmps/geometry/hump.hpp"

#include <memory>
#include <ostream>
#include <string>

namespace wcmps::geometry::test {

struct MeshCase {
  std::string name;
  std::shared_ptr<const BedCurve> bed;
  double yTop;
  double cellSize;
  Coarsening coarsening{};

  [[nodiscard]] BlockMeshSpec spec() const {
    BlockMeshSpec s{*bed, yTop, cellSize, cellSize};
    s.coarsening = coarsening;
    return s;
  }
};

inline void PrintTo(const MeshCase& c, std::ostream* os) { *os << c.name; }

inline std::vector<MeshCase> meshCases() {
  return {{"ogee45", std::make_shared<WesOgee>(ogee45()), 0.15, 0.005},
          {"ogee60", std::make_shared<WesOgee>(ogee60()), 0.15, 0.015},
          {"hump", std::make_shared<Hump>(), 0.80, 0.03},
          // the lean 60 degree scene's coarse mesh: a shallow approach, its pool and the
          // approach upstream of x = -0.35 m coarsened to three cells
          {"ogee60_lean_coarsened", std::make_shared<WesOgee>(ogee60Lean()), 0.15, 0.01, Coarsening{0.03, -0.35}}};
}

}  // namespace wcmps::geometry::test
