// Synthetic inputs for the comparison tests: the same analytic flow written as
// an MPS run (a particle lattice, .vtp + .pvd, with VTK's writer) and as a
// reconstructed OpenFOAM case (blockMesh on a uniform box, fields as nonuniform
// lists at the known cell centres). Whatever the tool reads back can then be
// checked against the formulas.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace synth {

namespace fs = std::filesystem;

struct Scene {
  double spacing = 0.02;          // MPS lattice spacing Δl [m]
  double lx = 1.0, ly = 1.0;      // box [0, lx] x [0, ly]; particles fill 0 < x < lx
  int nx = 50, ny = 50;           // VOF cells
  double rho = 1000.0, g = 9.81;
  std::function<double(double x, double t)> surface;        // water below it
  std::function<double(double t)> front;                    // water only at x < front(t); empty: everywhere
  std::function<double(double x, double y, double t)> u, v; // velocity [m/s]
  bool wallRows = true;           // a wall row at y = -Δl/2 and two dummy rows below it

  // Hydrostatic pressure below the surface.
  [[nodiscard]] double p(double x, double y, double t) const { return rho * g * (surface(x, t) - y); }
};

// particles.pvd + particles_NNNNNN.vtp, one per time.
struct MpsOptions {
  bool pressure = true;  // write the pressure array
};
void writeMpsRun(const fs::path& dir, const Scene& s, const std::vector<double>& times, MpsOptions o = {});

// system/, constant/polyMesh (blockMesh), 0/ with fields that must never be read,
// and <t>/U, p, alpha.water for each time.
struct FoamOptions {
  std::vector<double> timesWithoutAlpha;  // leave alpha.water out at these times
};
void writeFoamCase(const fs::path& dir, const Scene& s, const std::vector<double>& times, FoamOptions o = {});

// "a,b\n" rows from (x, y) pairs, with a header and a comment line.
void writeCsv(const fs::path& file, const std::string& header, const std::vector<std::pair<double, double>>& rows);

void writeText(const fs::path& file, const std::string& text);

// A fresh folder under the test binary dir, named after the running test.
[[nodiscard]] fs::path freshDir(const std::string& name);

}  // namespace synth
