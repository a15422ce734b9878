// What an inlet and an outlet of a case are (the [inlet] and [outlet] tables of
// mpsCases/README.md). Here, below case/, so that the boundaries take them without
// knowing the whole case. The member initialisers are the case file's defaults (the
// loader reads them back), except where a default follows from other keys.
#pragma once

#include <cmath>

namespace wcmps {

// Open boundaries, method §4 (particle recycling). x runs downstream.
enum class InletType { None, Buffer, Fixed };
enum class InletMode { DepthVelocity, Discharge };
enum class InletProfile { Uniform, Power };
enum class OutletType { None, Free, Depth };

struct InletSpec {
  InletType type = InletType::None;
  InletMode mode = InletMode::DepthVelocity;
  InletProfile profile = InletProfile::Uniform;
  double x = 0.0;         // inner edge: particles downstream of it are fluid
  double bed = 0.0;       // y of the bed at the inlet; rows at bed + (k - rowShift) dl
  double rowShift = 0.0;  // CaseConfig::cellShift(): rows and columns on cell centres
  double depth = 0.0;     // m (initial depth in discharge mode)
  double velocity = 0.0;  // m/s, depth-and-velocity mode (mean over the depth)
  double discharge = 0.0; // m^2/s, discharge mode
  double powerExponent = 7.0;  // u ~ (y/h)^(1/m) for the power profile
  int layers = 0;              // buffer length / fixed inlet thickness in spacings (case: ceil(re_laplacian))
  double depthGaugeOffset = 0.0;  // discharge mode: depth measured this far downstream (m; case: 5 dl)
  double depthRelaxation = 0.1;   // s, discharge mode: time constant of the depth update
  double minGap = 0.95;           // fixed: free room (spacings) a new particle needs
  // s: the inflow velocity rises linearly from 0 over it. The pool starts at rest: a
  // buffer moving at full speed from t = 0 rams it (a water hammer of rho c0 u, 3.9 kPa on
  // the 45 deg ogee, which threw a surface particle off next to the inlet at dl = 2.5 mm).
  double rampTime = 0.2;
};

struct OutletSpec {
  OutletType type = OutletType::None;
  double x = 0.0;       // outlet plane (free) or outlet wall (depth)
  double sinkY = -INFINITY;  // free: particles below this also leave (a falling nappe)
  double bed = 0.0;     // depth: y of the bed at the outlet
  double depth = 0.0;   // depth: the prescribed outlet depth
  double rowShift = 0.0;  // CaseConfig::cellShift(): rows on bed + (k - rowShift) dl
};

}  // namespace wcmps
