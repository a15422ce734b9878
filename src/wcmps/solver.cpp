#include "wcmps/solver.hpp"

#include "wcmps/case/scene_builder.hpp"
#include "wcmps/physics/particle_shifting.hpp"
#include "wcmps/physics/pressure_evolution.hpp"
#include "wcmps/physics/pressure_term.hpp"
#include "wcmps/physics/surface_tension_clip.hpp"
#include "wcmps/physics/wall_pressure.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace wcmps {

namespace {
constexpr long kWallCheckInterval = 20;  // steps between the through-the-wall checks
constexpr double kMaxStepSpacings = 0.5;  // the most a particle may move in a step, in dl
// The neighbour lists' skin beyond r_e, in dl (or the step's pair margin where larger):
// a wider skin rebuilds less often but every sweep scans more pairs beyond r_e (measured:
// bench/README.md, "Neighbour lists kept over steps").
constexpr double kListSkin = 0.3;

PressureEvolutionSettings pressureEvolutionSettings(const CaseConfig& c) {
  return {.eos = c.eos,
          .diffusion = c.densityDiffusion,
          .slopeDivergence = c.pressure.form == PressureGradientForm::Conservative,
          .gravity = c.gravity,
          .volumeRelaxation = c.volumeRelaxation,
          .diffusionInterior = c.diffusionInterior,
          .divergenceCorrection = c.divergenceCorrection};
}

class PhaseTimer {
 public:
  PhaseTimer(double& total) : total_(total), start_(omp_get_wtime()) {}
  ~PhaseTimer() { total_ += omp_get_wtime() - start_; }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& total_;
  double start_;
};
}  // namespace

Solver::Solver(const CaseConfig& config, Particles particles)
    : config_(config),
      particles_(std::move(particles)),
      // Cells wide enough for the lists' reach (updateNeighbours): the density radius and
      // a skin of up to dl, the larger radius and the usual skin.
      grid_(config.domain, std::max(std::max(config.reLaplacianMetres(), config.reDensityMetres()) + kListSkin * config.spacing,
                                    config.reDensityMetres() + config.spacing)),
      constants_(operatorConstants(config)),
      viscosity_{config.viscosity, config.sps, config.smagorinsky, config.wallLaw, config.cellShift() * config.spacing},
      boundaries_(config),
      wallDistance_(config.walls) {
  if (config.integratedWalls)
    solid_.emplace(config.walls, SolidShareSettings{.spacing = config.spacing,
                                                    .reDensity = config.reDensityMetres(),
                                                    .reLaplacian = config.reLaplacianMetres(),
                                                    .layerShift = config.cellShift(),
                                                    .shape = config.kernel});
  scratch_.resize(particles_.size());
  // Before the first step the water is taken to be in hydrostatic balance, -grad p / rho = -g.
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    particles_.apx[i] = static_cast<float>(-config_.gravity.x());
    particles_.apy[i] = static_cast<float>(-config_.gravity.y());
  }
  updateNeighbours();
  numberDensityAndPressure(0.0);  // so that the state at t = 0 carries n and p
  lastGood_.assign(particles_);
  flow_.viscosity = config_.viscosity;
  flow_.speed = particles_.largestFluidSpeed();
  chooseTimeStep();
}

std::optional<Instability> Solver::step() {
  updateNeighbours();
  if (const std::size_t i = neighbours_.overflow(); i != NeighbourList::kNoOverflow)
    return Instability{steps_, time_, particles_.id[i], particles_.position(i),
                       "particles collapsed onto each other: more than 65,535 within the neighbour radius"};
  predict();
  numberDensityAndPressure(dt_.dt);
  auto failure = correct();
  if (!failure && config_.shifting) shift();
  time_ += dt_.dt;
  ++steps_;
  if (!failure) applyBoundaries();
  if (!failure && steps_ % kWallCheckInterval == 0) failure = checkWalls();
  if (failure) return failure;
  if (steps_ % kWallCheckInterval == 0) {
    lastGood_.assign(particles_);
    lastGoodTime_ = time_;
  }
  chooseTimeStep();
  return std::nullopt;
}

void Solver::updateNeighbours() {
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::Neighbours)]);
  // The lists hold every pair within r_e while no two particles have closed in by more
  // than the skin. This step's sweeps run at the particles' positions now (viscous
  // term, at r_e of the Laplacian, the far part) and after they move in the step
  // (number density, pressure, at r_e of the density, the near part): the lists are kept
  // while twice the farthest drift since the build fits in the far skin, and with the
  // step's pair margin in the near one.
  const double margin = pairMargin();
  if (!listsStale_) {
    drift_ = largestDrift();
    if (2.0 * drift_ + margin <= listSkin_ && 2.0 * drift_ <= farSkin_) return;
  }
  grid_.update(particles_);
  // The near skin takes the margin where it is larger (at most dl, pairMargin's bound);
  // the far one what the cells leave beyond the larger radius.
  const double reDensity = config_.reDensityMetres(), far = std::max(config_.reLaplacianMetres(), reDensity);
  listSkin_ = std::max(kListSkin * config_.spacing, margin);
  farSkin_ = std::min(listSkin_, grid_.cellSize() - far);
  // Where every wall layer takes its pressure from the fluid (generalized walls), nothing
  // sums over a pair of two wall or dummy particles but their own number density, which
  // then counts the fluid only (the particle files show it; no step reads it).
  const bool wallsFromFluid = config_.pressure.dummyPressure;
  neighbours_.build(particles_, grid_, reDensity, listSkin_, far, farSkin_, wallsFromFluid, !wallsFromFluid);
  const auto count = static_cast<long>(grid_.activeCount());
  builtX_.resize(static_cast<std::size_t>(count));
  builtY_.resize(static_cast<std::size_t>(count));
  double largest = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (long i = 0; i < count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    builtX_[k] = static_cast<float>(particles_.x[k]);
    builtY_[k] = static_cast<float>(particles_.y[k]);
    largest = std::max({largest, std::abs(particles_.x[k]), std::abs(particles_.y[k])});
  }
  // One ulp of the largest coordinate: more than x's and y's rounding (half an ulp each) together.
  builtRounding_ = largest * std::numeric_limits<float>::epsilon();
  drift_ = 0.0;
  listsStale_ = false;
  ++listBuilds_;
}

double Solver::largestDrift() const {
  const auto count = static_cast<long>(grid_.activeCount());
  const double* x = particles_.x.data();
  const double* y = particles_.y.data();
  const float* x0 = builtX_.data();
  const float* y0 = builtY_.data();
  const Kind* kind = particles_.kind.data();
  double largest2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : largest2)
  for (long i = 0; i < count; ++i) {
    if (kind[i] == Kind::Storage) continue;  // returned and parked since the build
    const double dx = x[i] - x0[i], dy = y[i] - y0[i];
    largest2 = std::max(largest2, dx * dx + dy * dy);
  }
  return std::sqrt(largest2) + builtRounding_;
}

double Solver::pairMargin() const {
  // Each particle moves dt (|u*| + |du|) in a step; bound it by the last step's largest
  // speed and acceleration (gravity at least), doubled for the change within the step,
  // and by dl/2, the most correct() lets it move.
  const double a = std::max(flow_.acceleration, config_.gravity.norm());
  const double move = 2.0 * dt_.dt * (flow_.speed + dt_.dt * a);
  return 2.0 * std::min(move, kMaxStepSpacings * config_.spacing);
}

void Solver::sampleSolid() {
  if (!solid_) return;
  const auto count = static_cast<long>(grid_.activeCount());
  scratch_.solid.resize(particles_.size());
  const Particles& ps = particles_;
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    scratch_.solid[i] = ps.kind[i] == Kind::Storage ? SolidShare{} : solid_->at(ps.x[i], ps.y[i]);
  }
}

void Solver::predict() {
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::Prediction)]);
  sampleSolid();
  flow_.viscosity = computeEffectiveViscosity(particles_, neighbours_, constants_, viscosity_, scratch_, solidShares());
  viscousAcceleration(particles_, neighbours_, constants_, viscosity_, dt_.dt, scratch_, solidShares());
  const auto count = static_cast<long>(grid_.activeCount());
  const double dt = dt_.dt, gx = config_.gravity.x(), gy = config_.gravity.y();
  Particles& ps = particles_;
#pragma omp parallel for schedule(static)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    scratch_.ax[i] += gx;  // kept: the dt bound uses the whole acceleration
    scratch_.ay[i] += gy;
    ps.u[i] += dt * scratch_.ax[i];  // (14)-(15): u* = u + dt (visc + g)
    ps.v[i] += dt * scratch_.ay[i];
    ps.x[i] += dt * ps.u[i];         // (16): r* = r + dt u*
    ps.y[i] += dt * ps.v[i];
  }
}

void Solver::numberDensityAndPressure(double dt) {
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::NumberDensity)]);
  const bool continuity = config_.densityModel == DensityModel::Continuity;
  if (continuity) scratch_.pOld = particles_.p;
  sampleSolid();
  // n and the surface flags by eqs. (5) and (22) in both models (output, shifting).
  maxDensityError_ =
      wcmps::numberDensityAndPressure(particles_, neighbours_, constants_, config_.eos, config_.pressure, solidShares());
  if (continuity) {
    const PressureEvolutionSettings settings = pressureEvolutionSettings(config_);
    // Buffer particles keep their prescribed pressure; fluid particles advance theirs
    // (at t = 0, dt = 0: the initial pressure stands).
    for (std::size_t i = 0; i < particles_.size(); ++i)
      if (particles_.kind[i] == Kind::InflowBuffer) particles_.p[i] = scratch_.pOld[i];
    evolvePressure(particles_, neighbours_, constants_, settings, dt, scratch_.pOld, scratch_, solidShares());
  }
  if (config_.tension == Tension::Interior) clipTensionNearSurface(particles_, neighbours_, constants_);
  if (const auto extension = wallExtensionOf(config_.wallPressure))
    extrapolateWallPressure(particles_, neighbours_, constants_, config_.density, config_.gravity, config_.eos.clampNegative,
                            *extension);
  runMaxDensityError_ = std::max(runMaxDensityError_, maxDensityError_);
}

std::optional<Instability> Solver::correct() {
  {
    PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::Pressure)]);
    pressureAcceleration(particles_, neighbours_, constants_, config_.density, config_.pressure, scratch_, solidShares());
  }
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::Correction)]);
  const auto count = static_cast<long>(grid_.activeCount());
  const double dt = dt_.dt;
  const double maxSpeed = config_.eos.c0;
  const double maxStep = kMaxStepSpacings * config_.spacing;
  const Box box = config_.domain;
  Particles& ps = particles_;
  double accelerationMax = 0.0, speedMax = 0.0, moveMax = 0.0;
  long firstBad = std::numeric_limits<long>::max();
#pragma omp parallel for schedule(static) reduction(max : accelerationMax, speedMax, moveMax) reduction(min : firstBad)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (!ps.isFluid(i)) continue;
    const double du = dt * scratch_.px[i], dv = dt * scratch_.py[i];
    moveMax = std::max(moveMax, dt * (std::sqrt(ps.u[i] * ps.u[i] + ps.v[i] * ps.v[i]) + std::sqrt(du * du + dv * dv)));  // |u*| + |du|
    ps.apx[i] = static_cast<float>(scratch_.px[i]);
    ps.apy[i] = static_cast<float>(scratch_.py[i]);
    ps.u[i] += du;  // (17): u^{t+1} = u* - dt/rho grad p
    ps.v[i] += dv;
    ps.x[i] += dt * du;  // (17): r^{t+1} = r* + dt (u^{t+1} - u*)
    ps.y[i] += dt * dv;
    const double axi = scratch_.ax[i] + scratch_.px[i], ayi = scratch_.ay[i] + scratch_.py[i];
    accelerationMax = std::max(accelerationMax, std::sqrt(axi * axi + ayi * ayi));
    const double speed = std::sqrt(ps.u[i] * ps.u[i] + ps.v[i] * ps.v[i]);  // NaN or inf when not finite
    const bool finite = std::isfinite(ps.x[i]) && std::isfinite(ps.y[i]) && std::isfinite(speed);
    if (finite) speedMax = std::max(speedMax, speed);
    if (!finite || speed > maxSpeed || speed * dt > maxStep || !box.contains(ps.x[i], ps.y[i]))
      firstBad = std::min(firstBad, il);
  }
  flow_.acceleration = accelerationMax;
  flow_.speed = speedMax;
  // Two particles closed in by more than the lists' skin: a pair within r_e may be
  // missing from this step's sums (counted; the tests require none).
  if (2.0 * (drift_ + moveMax) > listSkin_) ++listMarginMisses_;
  if (config_.densityModel == DensityModel::Continuity)
    addCorrectionDivergence(ps, neighbours_, constants_, pressureEvolutionSettings(config_), dt, scratch_, solidShares());
  if (firstBad == std::numeric_limits<long>::max()) return std::nullopt;
  const auto i = static_cast<std::size_t>(firstBad);
  const double speed = std::hypot(ps.u[i], ps.v[i]);
  Instability bad{steps_ + 1, time_ + dt, ps.id[i], ps.position(i), ""};
  if (!std::isfinite(ps.x[i]) || !std::isfinite(ps.y[i]) || !std::isfinite(speed))
    bad.reason = "position or velocity is not finite (NaN or inf)";
  else if (speed > maxSpeed)
    bad.reason = "speed " + std::to_string(speed) + " m/s exceeds the speed of sound c0 = " + std::to_string(maxSpeed) + " m/s";
  else if (speed * dt > maxStep)
    bad.reason = "moved more than half a particle spacing in one step";
  else
    bad.reason = "left the domain box";
  return bad;
}

void Solver::shift() {
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::Shifting)]);
  const double carried = config_.densityModel == DensityModel::Continuity ? config_.density : 0.0;
  const ShiftingSettings settings{config_.shiftingCoefficient, config_.flowSpeedScale(), config_.shiftingVelocityCorrection,
                                  carried};
  shiftParticles(particles_, neighbours_, constants_, settings, dt_.dt, scratch_);
}

std::optional<Instability> Solver::checkWalls() {
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::WallCheck)]);
  const Particles& ps = particles_;
  const auto count = static_cast<long>(grid_.activeCount());
  const double limit = -(1.0 + config_.cellShift()) * config_.spacing;  // beyond the first dummy layer
  long firstBad = std::numeric_limits<long>::max();
#pragma omp parallel for schedule(static) reduction(min : firstBad)
  for (long il = 0; il < count; ++il) {
    const auto i = static_cast<std::size_t>(il);
    if (ps.isFluid(i) && wallDistance_.fluidSide(ps.position(i)) < limit) firstBad = std::min(firstBad, il);
  }
  if (firstBad == std::numeric_limits<long>::max()) return std::nullopt;
  const auto i = static_cast<std::size_t>(firstBad);
  return Instability{steps_, time_, ps.id[i], ps.position(i), "fluid particle went through a wall"};
}

void Solver::applyBoundaries() {
  PhaseTimer t(phaseSeconds_[static_cast<std::size_t>(Phase::Boundaries)]);
  // Particles taken from storage: the next step sorts and builds anew (a returned one
  // is parked out of every list's reach: storage_pool.hpp).
  if (boundaries_.apply(particles_, grid_.activeCount(), dt_.dt, time_)) listsStale_ = true;
}

void Solver::chooseTimeStep() {
  dt_ = wcmps::chooseTimeStep(config_.timeControl, config_.spacing, config_.eos.c0, flow_);
}

}  // namespace wcmps
