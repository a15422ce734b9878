// Where a water fraction crosses 0.5: the interface both methods are read at
// (VOF alpha.water = 0.5; MPS kernel water fraction = 0.5). Linear interpolation
// between the two samples that bracket the crossing.
#pragma once

#include <span>

namespace mpsvof {

struct ColumnCrossing {
  enum class State { Surface, Dry, Submerged };
  State state = State::Dry;
  double height = 0.0;  // valid for Surface
};

// `heights` descend (top of the column first). The surface is the first place,
// coming down from the top, where the fraction reaches `level`: the upper
// interface, so spray or a nappe's air pocket below it does not matter.
// Submerged: water already at the top sample. Dry: no water in the column.
[[nodiscard]] ColumnCrossing topmostCrossing(std::span<const double> heights, std::span<const double> fraction,
                                             double level = 0.5);

// Along a line (parameter `s` ascending), the farthest crossing from water to
// air: the surge front. Returns false when there is no water on the line or
// water reaches its end (front beyond the line); otherwise `s` at the crossing.
[[nodiscard]] bool lastCrossing(std::span<const double> s, std::span<const double> fraction, double& at,
                                double level = 0.5);

}  // namespace mpsvof
