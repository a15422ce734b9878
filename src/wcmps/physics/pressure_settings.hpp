// The settings of the pressure half of the WC-MPS step (physics/pressure_term.hpp):
// method eq. (22)'s beta and the project's choices of gradient form and wall force.
#pragma once

#include "wcmps/physics/pressure_gradient_form.hpp"

namespace wcmps {

// The gradient of the integrated walls' mirror pressure p_i + grad p . (x - x_i):
// -rho0 a_p,i, the particle's own last pressure acceleration (Acceleration: it pumps the still
// tank's acoustic mode); rho0 g alone, Adami et al.'s static wall (Gravity); or along the wall's
// normal what the wall's kinematics ask of the particle, to follow its offset curve (the
// centripetal kappa |u_t|^2, kappa from solid_share.hpp) and to stop before it while closing in
// (u_n^2 / 2d), and the particle's own along the wall (Kinematic, the default).
enum class WallMirror { Acceleration, Gravity, Kinematic };

// The [mps] keys of the pressure half of the step (the EOS is the case's [eos]). The
// defaults are the case's: CaseConfig holds one of these and the loader reads it back.
struct PressureSettings {
  double beta = 0.97;             // free surface where n* <= beta n0, eq. (22)
  double surfaceAsymmetry = 0.0;  // free_surface.hpp; 0: eq. (22) alone
  // Conservative by default, symmetric in the paper's preset. On the accuracy battery the
  // conservative form raises C on every ogee by 0.1-0.2, brings both curved beds within 2 %
  // at the case files' spacing and the still tank's pressure within 0.4 % of the weight of
  // the water above (the symmetric form: 1.2-2.2 % below it; README, "The WC-MPS scheme");
  // in the still tank the Minimum form keeps injecting energy and the plain Difference form
  // blows up (mpsCases/README.md, measured).
  PressureGradientForm form = PressureGradientForm::Conservative;
  // Pairwise (false) in both presets: the normal-only wall force removes the wall friction
  // of the pairwise term (the curved beds' depths improve from +5.1 / +3.8 % to
  // +2.3 / +0.5 %) but lets the still tank's odd-even row pressure oscillation reach higher
  // (Hydrostatic.SettlesToRhoGH reads +4.0 % at 3/4 depth against its 3 %;
  // mpsCases/README.md, "The wall force").
  bool wallNormalOnly = false;
  bool corrected = false;  // the corrective matrix (below)
  // `[mps] divergence_correction` (corrected_divergence.hpp): beside the free surface each fluid
  // pair's pressure term is the adjoint of the corrected divergence, (A_i p_i + A_j p_j) e r.
  bool anisotropyCorrected = false;
  // epsilon of Monaghan's artificial pressure (`[mps] tensile_correction`;
  // physics/pressure_term.hpp): 0 off.
  double tensileCorrection = 0.0;
  // Dummy particles carry a pressure into the gradient as the wall particles do: resolved
  // from `[mps] wall_pressure = "generalized"` (case.hpp), never read from a key of its own.
  bool dummyPressure = false;
  // 1 / (rho0 c0^2) where each particle's volume in the pressure force is its volume at its
  // pressure, V = V0 / (1 + p / (rho0 c0^2)) (`[mps] particle_volume = "compressed"`,
  // physics/pressure_term.hpp); 0: every particle at the lattice volume V0.
  double volumeCompressibility = 0.0;
  // walls = "integrated": the gradient the mirror pressure carries into the solid
  // (`[mps] wall_mirror`, physics/pressure_term.hpp); mirrorGravity holds g.
  WallMirror mirror = WallMirror::Kinematic;
  double mirrorGravityX = 0.0, mirrorGravityY = 0.0;
};

}  // namespace wcmps
