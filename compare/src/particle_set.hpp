// One MPS output time as the comparison needs it: positions, kinds and the
// fields sampled on lines. Kinds follow the solver (method §4): 0 fluid, 1 wall,
// 2 dummy, 3 inflow buffer; 0 and 3 are water. Anything else (storage) is dropped
// on reading: it has no physical values.
#pragma once

#include "geometry.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace mpsvof {

enum class ParticleKind : std::uint8_t { Fluid = 0, Wall = 1, Dummy = 2, InflowBuffer = 3 };

[[nodiscard]] constexpr bool isWater(ParticleKind k) noexcept {
  return k == ParticleKind::Fluid || k == ParticleKind::InflowBuffer;
}

struct ParticleSet {
  std::vector<Point2> position;
  std::vector<ParticleKind> kind;
  std::vector<double> u, v;      // empty unless read
  std::vector<double> pressure;  // empty unless read

  [[nodiscard]] std::size_t size() const noexcept { return position.size(); }
};

// Reads a .vtp written by the solver. `velocity`/`pressure` say which arrays are
// required besides `kind`; a missing one is an InputError naming the file.
[[nodiscard]] ParticleSet readParticles(const std::filesystem::path& vtp, bool velocity, bool pressure);

}  // namespace mpsvof
