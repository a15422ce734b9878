// Time-step control. method eq. (21): dt <= C dl / c0 (C <= 1; 0.5 or less in the
// paper). [project] The default counts the flow's own largest speed too,
// dt <= C dl / (c0 + |u|_max) (the acoustic bound of a wave carried by the flow,
// Monaghan 1992), so that a larger C stays safe where the flow is fast. Also bounded
// by the viscous limit dt <= f_nu dl^2 / nu_max (f_nu = 0.125) and the acceleration
// limit dt <= f_a sqrt(dl / a_max) (f_a = 0.25), and by a user cap; all from the
// current state, each step; the active bound is reported.
#pragma once

#include <string_view>

namespace wcmps {

enum class TimeStepBound { Courant, Viscous, Acceleration, Cap };

[[nodiscard]] std::string_view boundName(TimeStepBound b) noexcept;

// The speed the Courant bound divides by: c0 (eq. 21, the paper) or c0 + |u|_max.
enum class CourantSpeed { Sound, SoundPlusFlow };

// The defaults of [time] live here (the case loader reads them back).
struct TimeStepSettings {
  // 0.5 on c0 + |u|_max: the largest the paper allows, measured stable on the battery
  // and the dam break (mpsCases/README.md, "The time step").
  double courant = 0.5;
  CourantSpeed courantSpeed = CourantSpeed::SoundPlusFlow;
  double viscousFactor = 0.125;
  double accelerationFactor = 0.25;
  double maxDt = 1.0e-3;

  // The paper's scheme: eq. (21) as written, C = 0.2.
  [[nodiscard]] static TimeStepSettings paper() noexcept {
    TimeStepSettings c;
    c.courant = 0.2;
    c.courantSpeed = CourantSpeed::Sound;
    return c;
  }
};

// The flow's current extremes the bounds use (fluid particles, after the last step).
struct FlowMaxima {
  double speed = 0.0;
  double viscosity = 0.0;
  double acceleration = 0.0;
};

struct TimeStep {
  double dt = 0.0;
  TimeStepBound bound = TimeStepBound::Courant;
};

[[nodiscard]] TimeStep chooseTimeStep(const TimeStepSettings& control, double spacing, double c0, const FlowMaxima& flow);

}  // namespace wcmps
