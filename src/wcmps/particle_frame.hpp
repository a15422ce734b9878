// What a particle file holds of a state (io/vtk_output.hpp writes it): positions in double,
// velocity, pressure and number density in float as the file stores them, kind, free-surface
// flag and id; storage particles left out, as the file leaves them. The solver keeps its last
// good state as one: a failed run writes exactly what a frame of that step would have held,
// at 38 bytes a particle instead of the whole state's 70.
#pragma once

#include "wcmps/particles.hpp"

#include <cstdint>
#include <vector>

namespace wcmps {

struct ParticleFrame {
  std::vector<double> x, y;
  std::vector<float> u, v, p, n;
  std::vector<Kind> kind;
  std::vector<std::uint8_t> surface;
  std::vector<std::uint32_t> id;

  // The particles of ps but the storage ones, in their order (capacity kept between calls).
  void assign(const Particles& ps);
  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  // Bytes held by the arrays (capacity).
  [[nodiscard]] std::size_t bytes() const noexcept;
};

[[nodiscard]] ParticleFrame frameOf(const Particles& ps);

}  // namespace wcmps
