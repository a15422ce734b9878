// Inflow by particle recycling, method §4, both of the paper's variants: the row clock
// they share (Inflow) and the two ways particles cross x_in (BufferInflow, FixedInflow).
//
// Rows: particles enter on rows y_k = bed + k dl, k = 1..N (N dl = the inlet depth).
// Each row keeps the distance s_k that its newest particle has travelled; when
// s_k reaches dl a new particle is placed, which is eq. (24), one particle every
// k(y) = dl / (u(y) dt) steps, exact for a varying dt.
//
//  - Buffer (the paper's improved variant): a zone of `layers` columns upstream of
//    x_in filled with InflowBuffer particles that move at the row velocity u_k and
//    carry the hydrostatic pressure of the inlet depth. New particles appear at the
//    outer edge x_in - layers dl and become fluid when they cross x_in. Nothing is
//    fixed, so nothing reflects them. In discharge mode the depth N dl follows the
//    water level measured just downstream (relaxed with a time constant) and the
//    row velocities are scaled so that sum_k u_k dl = q. Fluid that flows back into
//    the buffer's rows or out past its outer edge leaves through the inlet (counted
//    as negative inflow).
//  - Fixed (the original variant, Shakibaeinia & Jin 2010): `layers` columns of
//    fixed InflowFixed particles upstream of x_in (EOS pressure, the row velocity
//    for the viscous term); new fluid particles appear at x_in between them and
//    the fluid. A particle is held back while the fluid is closer than
//    inlet.min_gap spacings to its insertion point (see apply()); the delay is made
//    up later.
#pragma once

#include "wcmps/boundaries/open_boundary_spec.hpp"
#include "wcmps/boundaries/storage_pool.hpp"

#include <memory>
#include <vector>

namespace wcmps {

class Inflow {
 public:
  // The variant of spec.type (Buffer or Fixed).
  [[nodiscard]] static std::unique_ptr<Inflow> make(const InletSpec& spec, double spacing, double density, double gravity);
  // (abstract: make() or a variant's constructor, which is this one)
  Inflow(const InletSpec& spec, double spacing, double density, double gravity);
  virtual ~Inflow() = default;

  // The inlet particles of the initial state (buffer or fixed layers).
  virtual void addInitialParticles(Particles& ps) const = 0;
  // Moves the buffer, converts and inserts particles; returns how many became fluid
  // (less those that flowed back out through the inlet).
  long apply(Particles& ps, StoragePool& pool, double dt, double time);

  [[nodiscard]] double depth() const noexcept { return depth_; }
  [[nodiscard]] double rowVelocity(int row) const;  // row 1..N, at the current ramp
  [[nodiscard]] int rows() const noexcept { return rows_; }
  struct State {
    double depth = 0.0;
    int rows = 0;
    long heldBack = 0;
    std::vector<double> travelled;
  };
  [[nodiscard]] State state() const { return {depth_, rows_, heldBack_, travelled_}; }
  void restore(const State& s) {
    depth_ = s.depth;
    rows_ = s.rows;
    heldBack_ = s.heldBack;
    if (s.travelled.size() == travelled_.size()) travelled_ = s.travelled;
  }
  // Fixed variant: insertions held back a step because the row's fluid was too close.
  [[nodiscard]] long heldBack() const noexcept { return heldBack_; }

 protected:
  // The variant's part of a step before the row clock; returns the particles that
  // became fluid (less those that left through the inlet).
  virtual long advance(Particles& ps, StoragePool& pool, double dt) = 0;
  // Where the row clock places new particles: the outer edge of the first column.
  [[nodiscard]] virtual double insertionEdge() const noexcept = 0;
  // Whether the particle due on row k (s: the distance its row has travelled) waits.
  [[nodiscard]] virtual bool holdBack(int /*row*/, double /*s*/) const noexcept { return false; }
  // Places the particle due on row k; returns how many became fluid by it.
  virtual long insert(Particles& ps, StoragePool& pool, int row, const Vec2& position, const Vec2& velocity) = 0;

  [[nodiscard]] double rowY(int row) const noexcept { return spec_.bed + (row - spec_.rowShift) * spacing_; }
  [[nodiscard]] int rowOf(double y) const noexcept;

  InletSpec spec_;
  double spacing_, density_, gravity_;
  double depth_;
  double ramp_;  // inlet.ramp_time: 0 ... 1, the share of the inflow velocity reached
  int rows_;
  int maxRows_;
  std::vector<double> travelled_;  // s_k, index k (1..maxRows)
  long heldBack_ = 0;
};

// The paper's improved variant: the buffer zone upstream of x_in.
class BufferInflow final : public Inflow {
 public:
  using Inflow::Inflow;
  void addInitialParticles(Particles& ps) const override;

 private:
  long advance(Particles& ps, StoragePool& pool, double dt) override;
  [[nodiscard]] double insertionEdge() const noexcept override { return spec_.x - spec_.layers * spacing_; }
  long insert(Particles& ps, StoragePool& pool, int row, const Vec2& position, const Vec2& velocity) override;
  [[nodiscard]] double bufferPressure(int row) const noexcept;
  void updateDepth(const Particles& ps, double dt);
};

// The original variant: fixed layers upstream of x_in, new fluid particles at x_in.
class FixedInflow final : public Inflow {
 public:
  using Inflow::Inflow;
  void addInitialParticles(Particles& ps) const override;

 private:
  long advance(Particles& ps, StoragePool& pool, double dt) override;
  [[nodiscard]] double insertionEdge() const noexcept override { return spec_.x; }
  [[nodiscard]] bool holdBack(int row, double s) const noexcept override;
  long insert(Particles& ps, StoragePool& pool, int row, const Vec2& position, const Vec2& velocity) override;
  void measureRowGaps(const Particles& ps);

  std::vector<double> rowGap_;  // free distance downstream of x_in, per row
};

}  // namespace wcmps
