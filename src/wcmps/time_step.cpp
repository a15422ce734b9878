#include "wcmps/time_step.hpp"

#include <cmath>

namespace wcmps {

std::string_view boundName(TimeStepBound b) noexcept {
  switch (b) {
    case TimeStepBound::Courant: return "courant";
    case TimeStepBound::Viscous: return "viscous";
    case TimeStepBound::Acceleration: return "acceleration";
    case TimeStepBound::Cap: return "max_dt";
  }
  return "unknown";
}

TimeStep chooseTimeStep(const TimeStepControl& control, double spacing, double c0, double nuMax,
                        double accelerationMax) {
  TimeStep best{control.courant * spacing / c0, TimeStepBound::Courant};
  auto consider = [&](double dt, TimeStepBound bound) {
    if (dt < best.dt) best = {dt, bound};
  };
  if (nuMax > 0.0) consider(control.viscousFactor * spacing * spacing / nuMax, TimeStepBound::Viscous);
  if (accelerationMax > 0.0) consider(control.accelerationFactor * std::sqrt(spacing / accelerationMax), TimeStepBound::Acceleration);
  consider(control.maxDt, TimeStepBound::Cap);
  return best;
}

}  // namespace wcmps
