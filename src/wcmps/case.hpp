// A scene as the solver sees it, typed and validated: what mpsCases/*.toml holds
// (documented key by key in mpsCases/README.md). SI units throughout.
#pragma once

#include "wcmps/neighbours.hpp"
#include "wcmps/physics/eos.hpp"
#include "wcmps/time_step.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

enum class PressureGradientForm {
  Minimum,     // Koshizuka & Oka: phi_i replaced by min_j phi_j, always repulsive
  Difference,  // plain eq. (9)
  Symmetric,   // p_i + p_j in place of p_j - p_i: pairwise antisymmetric, conserves momentum
};

struct WallSpec {
  std::string name;
  std::vector<Vec2> points;
  bool fluidOnLeft = true;  // side of the direction of travel that holds the fluid
};

struct FluidBlock {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  Vec2 velocity{0.0, 0.0};
};

struct Probe {
  std::string name;
  Vec2 position{0.0, 0.0};
};

struct CaseConfig {
  std::string name;
  std::filesystem::path file;

  // particles
  double spacing = 0.0;
  Vec2 latticeOrigin{0.0, 0.0};

  // physics
  double density = 1000.0;
  double viscosity = 1.0e-6;  // molecular, m^2/s
  Vec2 gravity{0.0, -9.81};
  bool sps = true;
  double smagorinsky = 0.18;

  // MPS
  double reDensity = 2.1;    // in spacings: number density, gradient, divergence
  double reLaplacian = 3.1;  // in spacings: Laplacian
  double beta = 0.97;
  // Symmetric by default: in the still tank the Minimum form keeps injecting
  // energy and the plain Difference form blows up (mpsCases/README.md, measured).
  PressureGradientForm gradientForm = PressureGradientForm::Symmetric;
  int dummyLayers = 0;  // resolved: enough to fill the largest r_e

  // equation of state (c0 resolved from c0 or u_max x ratio)
  EquationOfState eos;
  std::optional<double> uMax;
  std::optional<double> soundSpeedRatio;

  // time
  TimeStepControl timeControl;
  double endTime = 0.0;
  double outputInterval = 0.0;
  double probeInterval = 0.0;

  std::vector<WallSpec> walls;
  std::vector<FluidBlock> fluid;
  std::vector<Probe> probes;
  Box domain;  // particles leaving it make the run unstable

  [[nodiscard]] double reDensityMetres() const noexcept { return reDensity * spacing; }
  [[nodiscard]] double reLaplacianMetres() const noexcept { return reLaplacian * spacing; }
};

}  // namespace wcmps
