// What `wcmps check` prints of a resolved case: counts by kind, dl, r_e, n0, lambda, c0,
// dt and its bound, the turbulence, the open boundaries and the output times.
#pragma once

#include "wcmps/case/case.hpp"
#include "wcmps/particles.hpp"

#include <string>

namespace wcmps {

[[nodiscard]] std::string describeResolvedCase(const CaseConfig& config, const Particles& ps);
// The same as one JSON object (`wcmps check --json`), for scripts: SI units, lengths in m.
[[nodiscard]] std::string describeResolvedCaseJson(const CaseConfig& config, const Particles& ps);

}  // namespace wcmps
