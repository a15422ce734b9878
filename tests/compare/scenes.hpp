// The synthetic scenes the end-to-end tests share, with their lines files.
#pragma once

#include "synthetic.hpp"

#include <filesystem>
#include <string>

namespace synth {

// Water under f(x) = 0.5 + 0.1 sin(pi x) on [0, 1], u = 0.5 + y + 0.2 (t - 0.2),
// v = 0.2 x - 0.1, hydrostatic p. MPS Δl = 0.02, VOF 50 x 50 cells (h = 0.02).
// Outputs at t = 0.1, 0.2, 0.3: the window mean of u is 0.5 + y.
[[nodiscard]] Scene smoothScene();
[[nodiscard]] double smoothSurface(double x);

struct Prepared {
  std::filesystem::path dir, mps, vof, lines, out;
};

// Writes the MPS run, the VOF case, references and lines file of the smooth scene.
[[nodiscard]] Prepared prepareSmooth(const std::string& name, MpsOptions mps = {}, FoamOptions vof = {});

// "--lines L --mps M --vof V --out O" for a prepared scene (each part optional).
[[nodiscard]] std::string args(const Prepared& p, bool mps = true, bool vof = true);

}  // namespace synth
