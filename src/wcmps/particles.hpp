// Particle store as a structure of arrays (DESIGN: flat arrays, sorted by cell).
// Kinds follow method §4: fluid; wall particles on the boundary (they take part in
// the pressure calculation); dummy particles behind them (they only fill the
// kernel support); the open boundaries' inflow-buffer particles (move at the inlet
// velocity with the inlet's hydrostatic pressure), fixed inlet particles (the
// original inflow variant: fixed, with the inlet velocity, EOS pressure like a
// wall) and storage particles (no physical values, never output).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace wcmps {

using Vec2 = Eigen::Vector2d;

enum class Kind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2, InflowBuffer = 3, Storage = 4, InflowFixed = 5 };

[[nodiscard]] const char* kindName(Kind kind) noexcept;
// Wall and dummy particles: the solid the fluid sees.
[[nodiscard]] constexpr bool isSolid(Kind kind) noexcept { return kind == Kind::Wall || kind == Kind::Dummy; }

struct Particles {
  std::vector<double> x, y;    // position (m)
  std::vector<double> u, v;    // velocity (m/s)
  std::vector<double> p;       // pressure (Pa)
  std::vector<double> n;       // number density, eq. (5)
  std::vector<Kind> kind;
  std::vector<std::uint8_t> surface;  // 1 when eq. (22) marks a free-surface particle
  std::vector<std::uint32_t> id;      // stable across re-sorts
  std::vector<float> nx, ny;          // wall particles: unit normal into the fluid (wall law)
  // Fluid particles: the last step's pressure acceleration -(1/rho0) grad p, m/s^2 (the
  // generalized walls extrapolate the fluid's pressure with it: physics/wall_pressure.hpp).
  std::vector<float> apx, apy;

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  [[nodiscard]] Vec2 position(std::size_t i) const { return {x[i], y[i]}; }
  [[nodiscard]] Vec2 velocity(std::size_t i) const { return {u[i], v[i]}; }
  [[nodiscard]] bool isFluid(std::size_t i) const noexcept { return kind[i] == Kind::Fluid; }

  void add(Kind k, const Vec2& position, const Vec2& velocity = Vec2::Zero());
  void reserve(std::size_t count);
  [[nodiscard]] std::size_t count(Kind k) const noexcept;
  // The largest |u| of the fluid particles (0 when there are none).
  [[nodiscard]] double largestFluidSpeed() const noexcept;
  // The highest fluid particle's y within |x_i - x| < halfWidth (-inf when there is none):
  // the one surface search of the gauges and of the buffer inlet's depth gauge.
  [[nodiscard]] double topFluidY(double x, double halfWidth) const noexcept;
  // Bytes held by the arrays (capacity).
  [[nodiscard]] std::size_t bytes() const noexcept;
  // Reorders every array so that new index i holds old index order[i].
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace wcmps
