// Time-step control. method eq. (21): dt <= C dl / c0 (C <= 1; 0.5 or less in the
// paper). [project] Also bounded by the viscous limit dt <= f_nu dl^2 / nu_max
// (f_nu = 0.125) and the acceleration limit dt <= f_a sqrt(dl / a_max)
// (f_a = 0.25), and by a user cap; the active bound is reported.
#pragma once

#include <string_view>

namespace wcmps {

enum class TimeStepBound { Courant, Viscous, Acceleration, Cap };

[[nodiscard]] std::string_view boundName(TimeStepBound b) noexcept;

struct TimeStepControl {
  double courant = 0.2;
  double viscousFactor = 0.125;
  double accelerationFactor = 0.25;
  double maxDt = 1.0;
};

struct TimeStep {
  double dt = 0.0;
  TimeStepBound bound = TimeStepBound::Courant;
};

[[nodiscard]] TimeStep chooseTimeStep(const TimeStepControl& control, double spacing, double c0, double nuMax,
                                      double accelerationMax);

}  // namespace wcmps
