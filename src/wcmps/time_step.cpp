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

TimeStep chooseTimeStep(const TimeStepSettings& control, double spacing, double c0, const FlowMaxima& flow) {
  const double speed = control.courantSpeed == CourantSpeed::SoundPlusFlow ? c0 + flow.speed : c0;
  TimeStep best{control.courant * spacing / speed, TimeStepBound::Courant};
  auto consider = [&](double dt, TimeStepBound bound) {
    if (dt < best.dt) best = {dt, bound};
  };
  if (flow.viscosity > 0.0) consider(control.viscousFactor * spacing * spacing / flow.viscosity, TimeStepBound::Viscous);
  if (flow.acceleration > 0.0)
    consider(control.accelerationFactor * std::sqrt(spacing / flow.acceleration), TimeStepBound::Acceleration);
  consider(control.maxDt, TimeStepBound::Cap);
  return best;
}

}  // namespace wcmps
