// The MPS run's particles.pvd: a ParaView collection listing one .vtp file per
// output time. VTK 9.1 has no vtkPVDReader (it lives in ParaView), so the XML is
// read with Boost.PropertyTree rather than by hand.
#pragma once

#include <filesystem>
#include <vector>

namespace mpsvof {

struct PvdEntry {
  double time = 0.0;
  std::filesystem::path file;  // resolved against the .pvd's folder
};

// Sorted by time. Throws InputError for a missing or malformed collection.
[[nodiscard]] std::vector<PvdEntry> readPvd(const std::filesystem::path& pvd);

}  // namespace mpsvof
