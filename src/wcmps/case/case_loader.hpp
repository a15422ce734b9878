// Reads and validates an mpsCases/*.toml file into a CaseConfig. Everything that
// can be checked before a particle is allocated is checked here: types, ranges,
// unknown keys, fluid inside the walls, r_e > dl, the particle count.
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/case/toml_reader.hpp"

#include <string>
#include <vector>

namespace wcmps {

// The most particles a case may ask for; beyond it the case is refused before
// anything is allocated (about 100 bytes a particle).
inline constexpr double kMaxParticles = 5.0e7;
// The most cells a case may ask for: the neighbour grid's, or a [mesh]'s box.
inline constexpr double kMaxCells = 2.0e8;

[[nodiscard]] CaseConfig loadCase(const std::string& file, const std::vector<std::string>& overrides = {});
// The same from the text of a case file (`name` stands for the file in messages).
[[nodiscard]] CaseConfig loadCaseText(std::string_view text, const std::string& name,
                                      const std::vector<std::string>& overrides = {});

}  // namespace wcmps
