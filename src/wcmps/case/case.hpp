// A scene as the solver sees it, typed and validated: what mpsCases/*.toml holds
// (documented key by key in mpsCases/README.md). SI units throughout.
//
// Names: a *Spec says what is there (a wall, an inlet, an outlet, a bed, a mesh); a
// *Settings says how a piece of the physics runs (pressure, viscosity, wall law, shifting,
// time step); CaseConfig is the whole case.
#pragma once

#include "wcmps/boundaries/open_boundary_spec.hpp"
#include "wcmps/geometry/bed_curve.hpp"
#include "wcmps/kernel.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/physics/eos.hpp"
#include "wcmps/physics/pressure_settings.hpp"
#include "wcmps/physics/wall_pressure.hpp"
#include "wcmps/physics/wall_law.hpp"
#include "wcmps/time_step.hpp"
#include "wcmps/wall_spec.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wcmps {

// Where the particles sit relative to the geometry (method §4, solid walls).
//  Geometry: each particle stands for a dl x dl cell, so the walls are cells too: the
//    first wall layer lies dl/2 behind the wall line, fluid starts dl/2 in front of it,
//    blocks are filled with cell centres and inlet rows sit at bed + (k - 1/2) dl. The
//    fluid's boundary is then the geometric wall.
//  BedLine: the paper's layout, wall particles on the line and fluid from dl in front
//    of it; the fluid's boundary is dl/2 above the geometric wall.
enum class WallLayout { Geometry, BedLine };

// The pressure a wall particle carries into the fluid's pressure gradient.
//  Eos: its own number density through the equation of state (20), as the fluid's.
//  Extrapolated: the kernel mean of its fluid neighbours' pressure plus the hydrostatic
//    difference, p_w = sum_f (p_f + rho0 g.(r_w - r_f)) W_wf / sum_f W_wf (static walls,
//    in the spirit of Adami, Hu & Adams 2012); 0 with no fluid neighbour.
//  Generalized: the same extrapolation for every solid layer, the dummy particles too, all
//    of which then enter the pressure gradient (Adami et al.'s generalized wall), each
//    fluid neighbour's pressure carried by its own last pressure acceleration.
//  Fitted: every solid layer too, from a linear fit to the fluid's pressures around it
//    (physics/wall_pressure.hpp).
enum class WallPressure { Eos, Extrapolated, Generalized, Fitted };

// The extrapolation each wall pressure but the EOS's runs every step.
[[nodiscard]] constexpr std::optional<WallExtension> wallExtensionOf(WallPressure w) noexcept {
  switch (w) {
    case WallPressure::Eos: return std::nullopt;
    case WallPressure::Extrapolated: return WallExtension::Hydrostatic;
    case WallPressure::Generalized: return WallExtension::Acceleration;
    case WallPressure::Fitted: return WallExtension::Fit;
  }
  return std::nullopt;
}

// Negative pressure from the equation of state (20).
//  Zero: clipped to zero everywhere (the paper's WC-MPS).
//  Keep: kept everywhere.
//  Interior: kept where no free-surface particle lies within r_e (surface_tension_clip.hpp).
enum class Tension { Zero, Keep, Interior };

// Where a fluid particle's pressure comes from.
//  Summation: its number density (5) through the equation of state (20), p = 0 on the
//    free surface (22) (the paper's WC-MPS).
//  Continuity: carried by the continuity equation with pressure diffusion
//    (physics/pressure_evolution.hpp); no surface flag enters the pressure.
enum class DensityModel { Summation, Continuity };

// The schemes, as presets of the keys above and below (mpsCases/README.md, the [mps] table).
//  Generalized, the default: the pressure evolved by the continuity equation with its own
//    diffusion and relaxed to the volume where the kernel is full, generalized walls (every
//    solid layer carries the fluid's pressure, extended by a linear fit:
//    WallPressure::Fitted), tension kept to a floor with Monaghan's artificial pressure
//    against clumping under it (PressureSettings::tensileCorrection), each particle's volume
//    in the pressure force at its pressure (PressureSettings::volumeCompressibility), and
//    the Wendland weight over 3.5 dl for every sum.
//  Summation: the pressure from the number density's sum through the equation of state,
//    zero on the free surface, wall and dummy particles with their own EOS pressure, the MPS
//    weight over 2.1 / 3.1 dl, the walls at the geometry and the conservative gradient: the
//    values of CaseConfig's member initialisers below.
//  Paper: Summation with the paper's own wall layout, gradient and time step.
enum class Scheme { Summation, Paper, Generalized };
// What a case that names no scheme gets: the generalized scheme reads C within a few
// per cent of WES on the ogees where the summation scheme is 9-14 % low
// (docs/validation/generalized-walls.md).
inline constexpr Scheme kDefaultScheme = Scheme::Generalized;

// How a case file spells a choice, in the order an error message lists them: read by the
// loader, printed by `wcmps check`.
template <class E, std::size_t N>
using ChoiceNames = std::array<std::pair<const char*, E>, N>;
inline constexpr ChoiceNames<Scheme, 3> kSchemeNames{
    {{"generalized", Scheme::Generalized}, {"summation", Scheme::Summation}, {"paper", Scheme::Paper}}};
inline constexpr ChoiceNames<WallMirror, 3> kWallMirrorNames{
    {{"acceleration", WallMirror::Acceleration}, {"gravity", WallMirror::Gravity}, {"kinematic", WallMirror::Kinematic}}};

template <class E, std::size_t N>
[[nodiscard]] constexpr const char* nameOf(const ChoiceNames<E, N>& names, E value) noexcept {
  for (const auto& [name, v] : names)
    if (v == value) return name;
  return "";
}

struct FluidBlock {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  Vec2 velocity{0.0, 0.0};
  bool clipToWalls = false;  // the block may reach behind walls; only the fluid side is filled
  bool hydrostatic = false;  // start with the hydrostatic pressure of the block's top (p only)
};

struct Probe {
  std::string name;
  Vec2 position{0.0, 0.0};
};

// A free-surface elevation gauge: the top of the fluid at station x, in probes.csv
// as NAME.eta (m, the top fluid particle + dl/2; empty when the station is dry).
struct Gauge {
  std::string name;
  double x = 0.0;
};

// The OpenFOAM side of a scene with a [bed]: `wcmps geometry --blockmesh` writes the
// mesh of the same bed (method §6: one geometry feeds both methods).
struct MeshSpec {
  double cellSize = 0.0;   // m, the medium mesh
  double top = 0.0;        // y of the atmosphere patch
  double thickness = 0.0;  // one cell in z
  // Coarsening (geometry::Coarsening) in units of the cell size, so that it follows
  // `--cell-size`: the largest cell over the cell size (1: uniform cells), and the x from
  // which the approach keeps the cell size (-inf: from the inlet).
  double farCellFactor = 1.0;
  double fineFrom = -std::numeric_limits<double>::infinity();
};

struct CaseConfig {
  std::string name;
  std::filesystem::path file;
  std::string canonical;  // the resolved case as TOML, less end time and checkpoint interval
  double checkpointInterval = 0.0;  // s; 0: no checkpoints

  // particles
  double spacing = 0.0;
  Vec2 latticeOrigin{0.0, 0.0};

  // physics
  double density = 1000.0;
  double viscosity = 1.0e-6;  // molecular, m^2/s
  Vec2 gravity{0.0, -9.81};
  bool sps = true;
  double smagorinsky = 0.18;
  WallLawSettings wallLaw;

  // MPS
  double reDensity = 2.1;    // in spacings: number density, gradient, divergence
  double reLaplacian = 3.1;  // in spacings: Laplacian
  KernelShape kernel = KernelShape::Mps;  // the weight of every sum (kernel.hpp)
  PressureSettings pressure;  // beta, surface asymmetry, gradient form, wall force, correction
  int dummyLayers = 0;  // resolved: enough to fill the largest r_e
  Scheme scheme = Scheme::Summation;  // the members' own values; a case file gets kDefaultScheme
  WallLayout wallLayout = WallLayout::Geometry;
  // `walls = "integrated"`: no wall or dummy particles; the walls' share of every sum from
  // the solid itself (solid_share.hpp) and a mirror pressure and velocity against it.
  bool integratedWalls = false;
  // Eos in both presets: Extrapolated is better on every flowing scene of the accuracy
  // battery at the case files' spacing but makes the still tank's pressure 3-5 x noisier
  // (README, "The WC-MPS scheme").
  WallPressure wallPressure = WallPressure::Eos;
  Tension tension = Tension::Zero;  // also sets eos.clampNegative (Zero)
  double tensionFloorFraction = 0.0;  // tension limited to this x rho0 U_max^2 (0: no limit)
  int wallSubdivision = 1;          // wall and dummy particles per spacing along a wall
  DensityModel densityModel = DensityModel::Summation;
  double densityDiffusion = 0.1;     // delta of physics/pressure_evolution.hpp
  bool diffusionInterior = false;    // physics/pressure_evolution.hpp: no diffusion with a free-surface particle
  bool divergenceCorrection = false;  // corrected_divergence.hpp: the divergence near the surface through M^-1
  bool compressedVolumes = false;    // physics/pressure_term.hpp: volumes at their pressure in the pressure force
  double volumeRelaxation = 0.0;     // physics/pressure_evolution.hpp: 0 off, else in diffusion times
  bool shifting = false;             // particle_shifting.hpp
  double shiftingCoefficient = 2.0;  // A of particle_shifting.hpp
  bool shiftingVelocityCorrection = true;

  // equation of state (c0 resolved from c0 or u_max x ratio)
  EquationOfState eos;
  std::optional<double> uMax;
  std::optional<double> soundSpeedRatio;  // unset: kDefaultSoundSpeedRatio
  static constexpr double kDefaultSoundSpeedRatio = 10.0;  // c0 = 10 u_max (method §3)

  // time
  TimeStepSettings timeControl;
  double endTime = 0.0;
  double outputInterval = 0.0;
  double probeInterval = 0.0;

  std::shared_ptr<const geometry::BedCurve> bed;  // [bed]: also the first wall
  std::optional<MeshSpec> mesh;
  std::vector<WallSpec> walls;
  std::vector<FluidBlock> fluid;
  std::vector<Probe> probes;
  std::vector<Gauge> gauges;
  std::optional<std::pair<double, double>> averagingWindow;  // [averaging]: the quasi-steady window
  InletSpec inlet;
  OutletSpec outlet;
  long storageParticles = 0;  // size of the storage pool
  std::string storageSource;  // "file:line:column: key 'storage.particles': ", for running out of it
  Box domain;  // particles leaving it make the run unstable

  [[nodiscard]] double reDensityMetres() const noexcept { return reDensity * spacing; }
  // How far (in spacings) the first wall layer lies behind a wall line, and the fluid
  // lattice is shifted off the lattice nodes: 1/2 for the Geometry layout, 0 for BedLine.
  [[nodiscard]] double cellShift() const noexcept { return wallLayout == WallLayout::Geometry ? 0.5 : 0.0; }
  [[nodiscard]] double reLaplacianMetres() const noexcept { return reLaplacian * spacing; }
  // The case's largest flow speed: eos.u_max, or c0 over the sound-speed ratio.
  [[nodiscard]] double flowSpeedScale() const noexcept {
    return uMax ? *uMax : eos.c0 / soundSpeedRatio.value_or(kDefaultSoundSpeedRatio);
  }
};

// The operator constants of a case (n0, lambda on the initial lattice, eq. 12).
[[nodiscard]] OperatorConstants operatorConstants(const CaseConfig& config);

}  // namespace wcmps
