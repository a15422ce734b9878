// A count of pieces (segments, chords, cells) from a ratio of lengths, refused past what
// any sampling could hold: casting a larger double to an integer is undefined behaviour,
// and a case file can ask for any ratio (a spacing of 1e-300 m).
#pragma once

#include <stdexcept>
#include <string>

namespace wcmps::geometry {

inline constexpr double kMaxWholeCount = 1.0e9;

// `ratio` (already rounded as the caller wants) as a long; std::invalid_argument naming
// `what` when it is not a finite number within [-kMaxWholeCount, kMaxWholeCount].
[[nodiscard]] inline long wholeCount(double ratio, const char* what) {
  if (!(ratio >= -kMaxWholeCount && ratio <= kMaxWholeCount))
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(ratio) +
                                " pieces, more than any sampling can hold (a spacing or cell size too small)");
  return static_cast<long>(ratio);
}

}  // namespace wcmps::geometry
