// The per-step scratch arrays the sweeps write into.
#pragma once

#include "wcmps/solid_share.hpp"

#include <cstddef>
#include <vector>

namespace wcmps {

// Per-step scratch arrays, sized once, reused every step.
struct Scratch {
  std::vector<double> ax, ay;  // prediction: viscous + gravity acceleration
  std::vector<double> px, py;  // correction: pressure acceleration
  std::vector<double> nuEff;   // molecular + eddy viscosity, m^2/s
  std::vector<double> shiftX, shiftY;  // particle shifting, m
  std::vector<double> shiftU, shiftV;  // its velocity correction, m/s
  std::vector<double> pOld;            // density = "continuity": pressures at the start of the step
  std::vector<double> pAdded;          // density = "continuity": the correction's share of p
  std::vector<double> volume;          // particle_volume = "compressed": V / V0 at the particle's pressure
  std::vector<SolidShare> solid;       // walls = "integrated": each fluid particle's share of the walls, where it is now
  [[nodiscard]] std::size_t bytes() const noexcept {
    std::size_t total = 0;
    for (const auto* a : {&ax, &ay, &px, &py, &nuEff, &shiftX, &shiftY, &shiftU, &shiftV, &pOld, &pAdded, &volume}) total += a->capacity() * sizeof(double);
    return total + solid.capacity() * sizeof(SolidShare);
  }
  void resize(std::size_t n) {
    // shift*: by shiftParticles, pOld, pAdded, volume: by assignment, when used
    for (auto* a : {&ax, &ay, &px, &py, &nuEff}) a->resize(n);
  }
};

}  // namespace wcmps
