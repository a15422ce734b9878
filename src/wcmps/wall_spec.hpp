// A wall of a scene: a polyline and the side that holds the fluid. Below case/ (which
// lists a case's walls) so that the wall distance and the outlet wall can use it.
#pragma once

#include "wcmps/particles.hpp"

#include <string>
#include <vector>

namespace wcmps {

struct WallSpec {
  std::string name;
  std::vector<Vec2> points;
  bool fluidOnLeft = true;  // side of the direction of travel that holds the fluid
};

}  // namespace wcmps
