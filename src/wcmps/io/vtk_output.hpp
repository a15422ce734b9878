// Particle output for ParaView: particles_NNNNNN.vtp (vtkXMLPolyDataWriter) each
// output interval, and particles.pvd listing them with their times (rewritten
// whole at every output, so it is always a valid collection).
// Point arrays: velocity (3 components, m/s), pressure (Pa), number_density,
// kind (0 fluid, 1 wall, 2 dummy, 3 inflow_buffer), free_surface (0/1), id.
// Storage particles are never written.
#pragma once

#include "wcmps/particle_frame.hpp"
#include "wcmps/particles.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace wcmps {

// Writes one .vtp file (atomically): a frame, or the frame of a state.
void writeParticlesVtp(const std::filesystem::path& file, const ParticleFrame& frame, double time);
void writeParticlesVtp(const std::filesystem::path& file, const Particles& ps, double time);

class ParticleSeriesWriter {
 public:
  explicit ParticleSeriesWriter(std::filesystem::path directory);
  // Writes particles_<index>.vtp and the updated particles.pvd; returns the .vtp path.
  std::filesystem::path write(const Particles& ps, double time);
  [[nodiscard]] std::size_t count() const noexcept { return entries_.size(); }
  [[nodiscard]] const std::vector<std::pair<double, std::string>>& entries() const noexcept { return entries_; }
  void resume(std::vector<std::pair<double, std::string>> entries) { entries_ = std::move(entries); }

 private:
  void writeCollection() const;
  std::filesystem::path directory_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace wcmps
