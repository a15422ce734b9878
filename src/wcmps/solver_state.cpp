// Solver state for checkpoints (issue: checkpoint and restart). Kept apart from the
// step so the algorithm in solver.cpp reads as method §3.
#include "wcmps/solver.hpp"

namespace wcmps {

SolverState Solver::saveState() {
  // A fresh sort puts the particles in the order a restored run starts from.
  grid_.update(particles_);
  listsStale_ = true;  // the sort moved the particles the lists point at
  SolverState s;
  s.particles = particles_;
  s.time = time_;
  s.steps = steps_;
  s.dt = dt_;
  s.flow = flow_;
  s.runMaxDensityError = runMaxDensityError_;
  s.boundaries = boundaries_.state();
  return s;
}

void Solver::restoreState(SolverState s) {
  particles_ = std::move(s.particles);
  time_ = s.time;
  steps_ = s.steps;
  dt_ = s.dt;
  flow_ = s.flow;
  runMaxDensityError_ = s.runMaxDensityError;
  boundaries_.restore(s.boundaries);
  scratch_.resize(particles_.size());
  grid_.update(particles_);  // already sorted: the order stays, the cells are rebuilt
  listsStale_ = true;
  lastGood_.assign(particles_);
  lastGoodTime_ = time_;
}

}  // namespace wcmps
