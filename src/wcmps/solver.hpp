// The fully explicit WC-MPS time step, method §3 (eqs. 14-17, 20-22), and its
// control (21). step() reads as the algorithm:
//   neighbours -> predict (viscosity + gravity) -> number density and pressure at
//   the predicted positions -> correct (pressure gradient) -> open boundaries
//   (inflow, outflow, recycling) -> stability -> dt.
#pragma once

#include "wcmps/boundaries/open_boundaries.hpp"
#include "wcmps/case/case.hpp"
#include "wcmps/neighbour_grid.hpp"
#include "wcmps/neighbour_list.hpp"
#include "wcmps/operator_constants.hpp"
#include "wcmps/particle_frame.hpp"
#include "wcmps/particles.hpp"
#include "wcmps/physics/viscous_term.hpp"
#include "wcmps/scratch.hpp"
#include "wcmps/solid_share.hpp"
#include "wcmps/time_step.hpp"
#include "wcmps/wall_distance.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

struct Instability {
  long step = 0;
  double time = 0.0;
  std::uint32_t particle = 0;  // stable particle id
  Vec2 position{0.0, 0.0};
  std::string reason;
};

// Everything a run needs to continue bit for bit (checkpoint and restart): the
// particles sorted by cell, the clock, the step control, the open boundaries.
struct SolverState {
  Particles particles;
  double time = 0.0;
  long steps = 0;
  TimeStep dt;
  FlowMaxima flow;
  double runMaxDensityError = 0.0;
  OpenBoundaries::State boundaries;
};

enum class Phase { Neighbours, Prediction, NumberDensity, Pressure, Correction, Shifting, Boundaries, WallCheck, Count };
inline constexpr std::array<const char*, static_cast<std::size_t>(Phase::Count)> kPhaseNames{
    "neighbours", "prediction", "number_density", "pressure", "correction", "shifting", "boundaries", "wall_check"};

class Solver {
 public:
  Solver(const CaseConfig& config, Particles particles);

  // One time step; returns the instability if the new state is not physical (the
  // state then holds the failed step; lastGoodState() the frame of the state before it).
  std::optional<Instability> step();

  [[nodiscard]] double time() const noexcept { return time_; }
  [[nodiscard]] long steps() const noexcept { return steps_; }
  [[nodiscard]] double dt() const noexcept { return dt_.dt; }
  [[nodiscard]] TimeStepBound dtBound() const noexcept { return dt_.bound; }
  [[nodiscard]] const Particles& particles() const noexcept { return particles_; }
  [[nodiscard]] const ParticleFrame& lastGoodState() const noexcept { return lastGood_; }
  [[nodiscard]] double lastGoodTime() const noexcept { return lastGoodTime_; }
  [[nodiscard]] const NeighbourGrid& grid() const noexcept { return grid_; }
  [[nodiscard]] const NeighbourList& neighbourList() const noexcept { return neighbours_; }
  // The lists' skin beyond r_e of the density at their last build, the steps whose motion outran what
  // was left of it (none expected: pairMargin's bound is twice the last step's), and how
  // many steps built new lists (the rest reused the last ones).
  [[nodiscard]] double listSkin() const noexcept { return listSkin_; }
  [[nodiscard]] long listMarginMisses() const noexcept { return listMarginMisses_; }
  [[nodiscard]] long listBuilds() const noexcept { return listBuilds_; }
  [[nodiscard]] const OperatorConstants& constants() const noexcept { return constants_; }
  [[nodiscard]] double maxDensityError() const noexcept { return maxDensityError_; }
  [[nodiscard]] double runMaxDensityError() const noexcept { return runMaxDensityError_; }
  [[nodiscard]] double phaseSeconds(Phase p) const noexcept { return phaseSeconds_[static_cast<std::size_t>(p)]; }
  [[nodiscard]] const OpenBoundaries& boundaries() const noexcept { return boundaries_; }
  // Bytes of the per-particle arrays: the state, the last good state, the scratch,
  // the cells, the neighbour lists and the integrated walls' table (capacities; the
  // benchmark's memory figure).
  [[nodiscard]] std::size_t bytes() const noexcept {
    return particles_.bytes() + lastGood_.bytes() + scratch_.bytes() + grid_.bytes() + neighbours_.bytes() +
           (builtX_.capacity() + builtY_.capacity()) * sizeof(float) + (solid_ ? solid_->bytes() : 0);
  }
  // Checkpoints: the state after a fresh sort by cell, so that a run restored from
  // it takes exactly the steps the uninterrupted run takes. solver_state.cpp.
  [[nodiscard]] SolverState saveState();
  void restoreState(SolverState state);

 private:
  void updateNeighbours();         // the lists for the step's sweeps: kept, or sorted by cell and rebuilt
  [[nodiscard]] double largestDrift() const;  // farthest any particle moved since the lists were built
  void predict();                  // (14)-(16)
  void numberDensityAndPressure(double dt); // (5), (20), (22)
  std::optional<Instability> correct();  // (17) and the per-particle stability checks
  std::optional<Instability> checkWalls();
  void shift();  // particle shifting, after the correction (particle_shifting.hpp)
  void applyBoundaries();          // inflow buffer, outflow, recycling (method §4)
  void chooseTimeStep();           // (21) and the viscous / acceleration bounds
  void sampleSolid();              // walls = "integrated": scratch_.solid at the positions now
  [[nodiscard]] const std::vector<SolidShare>* solidShares() const noexcept { return solid_ ? &scratch_.solid : nullptr; }
  [[nodiscard]] double pairMargin() const;  // how much two particles can close in this step

  const CaseConfig& config_;
  Particles particles_;
  ParticleFrame lastGood_;  // what its particle file would hold (particle_frame.hpp)
  double lastGoodTime_ = 0.0;
  NeighbourGrid grid_;
  NeighbourList neighbours_;
  OperatorConstants constants_;
  ViscositySettings viscosity_;
  Scratch scratch_;
  OpenBoundaries boundaries_;
  WallDistance wallDistance_;
  std::optional<SolidShareTable> solid_;  // walls = "integrated"
  TimeStep dt_;
  double time_ = 0.0;
  long steps_ = 0;
  FlowMaxima flow_;  // the time step's inputs, from the last step
  double listSkin_ = 0.0;  // beyond r_e of the density (the near part of the lists)
  double farSkin_ = 0.0;   // beyond the larger r_e (the whole list)
  double drift_ = 0.0;  // largestDrift() at the start of this step
  bool listsStale_ = true;  // particles sorted, or taken from storage, since the build
  long listMarginMisses_ = 0;
  long listBuilds_ = 0;
  std::vector<float> builtX_, builtY_;  // positions at the last build, to float's precision
  double builtRounding_ = 0.0;          // the most that rounding to float moved one
  double maxDensityError_ = 0.0;
  double runMaxDensityError_ = 0.0;
  std::array<double, static_cast<std::size_t>(Phase::Count)> phaseSeconds_{};
};

}  // namespace wcmps
