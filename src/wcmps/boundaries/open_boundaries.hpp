// The open boundaries of a case together (method §4): storage pool, inflow and
// outflow, with the bookkeeping summary.json reports (inflow_particles,
// outflow_particles, q_in and q_out over the last quarter, storage_min).
#pragma once

#include "wcmps/boundaries/inflow.hpp"
#include "wcmps/boundaries/outflow.hpp"
#include "wcmps/boundaries/storage_pool.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace wcmps {

struct CaseConfig;

class OpenBoundaries {
  struct Sample {
    double time;
    long in, out;  // cumulative counts
  };

 public:
  // What a checkpoint keeps (the rest follows from the case).
  struct State {
    Inflow::State inflow;
    long available = -1, fewest = -1;
    long inflowTotal = 0, outflowTotal = 0;
    std::vector<Sample> history;
  };
  [[nodiscard]] State state() const;
  void restore(const State& s);

  OpenBoundaries(const InletSpec& inlet, const OutletSpec& outlet, double spacing, double density, double gravity,
                 long storageParticles);
  // A case's inlet, outlet and storage; defined in case/case.cpp so that this folder
  // stays below case/.
  explicit OpenBoundaries(const CaseConfig& config);

  [[nodiscard]] bool active() const noexcept { return inflow_ != nullptr || outflow_.has_value(); }
  // Inlet layers, the outlet wall and the storage pool of the initial state.
  void addInitialParticles(Particles& ps) const;
  // After the correction of a step at `time` (end of the step). True when a particle
  // was taken from storage.
  bool apply(Particles& ps, std::size_t activeCount, double dt, double time);

  [[nodiscard]] long inflowParticles() const noexcept { return inflowTotal_; }
  [[nodiscard]] long outflowParticles() const noexcept { return outflowTotal_; }
  [[nodiscard]] long storageMin() const noexcept { return pool_.fewest(); }
  [[nodiscard]] const StoragePool& pool() const noexcept { return pool_; }
  [[nodiscard]] const Inflow* inflow() const noexcept { return inflow_.get(); }
  // Discharge per unit width (m^2/s) through the inlet and outlet between t0 and t1.
  [[nodiscard]] double dischargeIn(double t0, double t1) const;
  [[nodiscard]] double dischargeOut(double t0, double t1) const;

 private:
  [[nodiscard]] double rate(double t0, double t1, bool in) const;

  double spacing_;
  long storageParticles_;
  std::unique_ptr<Inflow> inflow_;
  std::optional<Outflow> outflow_;
  StoragePool pool_;
  long inflowTotal_ = 0, outflowTotal_ = 0;
  std::vector<Sample> history_;
};

}  // namespace wcmps
