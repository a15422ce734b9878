// The VOF side: a reconstructed interFoam case read with vtkOpenFOAMReader (time
// 0, the initial condition, skipped), sampled with vtkProbeFilter on the
// mid-plane z of the one-cell-thick 2D mesh. Values come from the reader's
// cell-to-point data (boundary points take the patch values), interpolated
// linearly inside each cell, as ParaView's Plot Over Line does. Wall pressure is
// taken from `p`, not p_rgh: the reader treats fixedFluxPressure on p_rgh as
// zero-gradient, while `p` on a wall is a calculated patch with its values written.
#pragma once

#include "method.hpp"

#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>

class vtkOpenFOAMReader;
class vtkUnstructuredGrid;

namespace mpsvof {

class VofCase final : public Method {
 public:
  // Throws InputError for a missing or decomposed case, no output time in
  // [start, end], or a field file absent at one of those times.
  VofCase(const std::filesystem::path& caseDir, double start, double end, bool velocity, bool pressure);
  ~VofCase() override;

  [[nodiscard]] std::string label() const override { return "VOF"; }
  [[nodiscard]] std::string source() const override { return case_.string(); }
  [[nodiscard]] const std::vector<double>& times() const override { return times_; }
  void load(std::size_t timeIndex) override;
  [[nodiscard]] PointFields sample(const std::vector<Point2>& points, const SampleRequest& what) const override;

 private:
  std::filesystem::path case_;
  std::vector<double> times_;
  std::vector<std::string> timeNames_;
  std::vector<std::string> fields_;
  vtkSmartPointer<vtkOpenFOAMReader> reader_;
  vtkSmartPointer<vtkUnstructuredGrid> mesh_;
  double zMid_ = 0.0;
};

}  // namespace mpsvof
