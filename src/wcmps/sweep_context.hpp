// What every particle sweep of a time step needs: the particles, the neighbour
// grid and the constants of the operators (method §2).
#pragma once

#include "wcmps/lattice_constants.hpp"
#include "wcmps/neighbours.hpp"
#include "wcmps/particles.hpp"

#include <type_traits>
#include <vector>

namespace wcmps {

struct OperatorConstants {
  double spacing = 0.0;
  double reDensity = 0.0;    // m, number density / gradient / divergence
  double reLaplacian = 0.0;  // m
  LatticeConstants density;    // n0 at reDensity
  LatticeConstants laplacian;  // n0 and lambda at reLaplacian
  double solidWeight = 1.0;    // weight of a wall or dummy particle: 1 / [mps] wall_subdivision
  [[nodiscard]] double weightOf(Kind kind) const noexcept {
    return kind == Kind::Wall || kind == Kind::Dummy ? solidWeight : 1.0;
  }
};

// Calls body(std::true_type) or body(std::false_type): a sweep written once whose
// option is a compile-time constant inside, so an option that is off costs nothing in
// the inner loop (a per-pair test of every option was 12 % of the default's step).
template <class Body>
void withOption(bool on, Body&& body) {
  if (on) body(std::true_type{});
  else body(std::false_type{});
}

// withOptions(body, a, b, ...) calls body(A, B, ...), each argument std::true_type or
// std::false_type as its flag is on or off: withOption nested once per flag, without the
// nesting in the sweep.
template <class Body>
void withOptions(Body&& body) {
  body();
}

template <class Body, class... Flags>
void withOptions(Body&& body, bool first, Flags... rest) {
  withOption(first, [&](auto flag) { withOptions([&](auto... flags) { body(flag, flags...); }, rest...); });
}

// Per-step scratch arrays, sized once, reused every step.
struct Scratch {
  std::vector<double> ax, ay;  // prediction: viscous + gravity acceleration
  std::vector<double> px, py;  // correction: pressure acceleration
  std::vector<double> nuEff;   // molecular + eddy viscosity, m^2/s
  std::vector<double> shiftX, shiftY;  // particle shifting, m
  std::vector<double> shiftU, shiftV;  // its velocity correction, m/s
  std::vector<double> pOld;            // density = "continuity": pressures at the start of the step
  [[nodiscard]] std::size_t bytes() const noexcept {
    std::size_t total = 0;
    for (const auto* a : {&ax, &ay, &px, &py, &nuEff, &shiftX, &shiftY, &shiftU, &shiftV, &pOld}) total += a->capacity() * sizeof(double);
    return total;
  }
  void resize(std::size_t n) {
    for (auto* a : {&ax, &ay, &px, &py, &nuEff, &shiftX, &shiftY, &shiftU, &shiftV}) a->resize(n);  // pOld: by assignment, when used
  }
};

}  // namespace wcmps
