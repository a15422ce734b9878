#include "vof_case.hpp"

#include "error.hpp"
#include "vtk_errors.hpp"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOpenFOAMReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProbeFilter.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>

#include <limits>
#include <sstream>

namespace mpsvof {

namespace fs = std::filesystem;

namespace {

constexpr const char* kAlpha = "alpha.water";

void checkCase(const fs::path& dir) {
  if (!fs::exists(dir)) throw InputError(dir, "VOF case not found");
  if (!fs::is_directory(dir)) throw InputError(dir, "not a folder: give the interFoam case directory");
  if (!fs::is_regular_file(dir / "system" / "controlDict"))
    throw InputError(dir / "system" / "controlDict", "not found: not an OpenFOAM case");
  if (!fs::exists(dir / "constant" / "polyMesh" / "points") && !fs::exists(dir / "constant" / "polyMesh" / "points.gz"))
    throw InputError(dir / "constant" / "polyMesh", "no mesh (run blockMesh; a decomposed case needs reconstructPar)");
}

bool fieldFileExists(const fs::path& dir, const std::string& field) {
  return fs::is_regular_file(dir / field) || fs::is_regular_file(dir / (field + ".gz"));
}

}  // namespace

VofCase::VofCase(const fs::path& caseDir, double start, double end, bool velocity, bool pressure) : case_(caseDir) {
  checkCase(case_);
  fields_.push_back(kAlpha);
  if (velocity) fields_.push_back("U");
  if (pressure) fields_.push_back("p");

  reader_ = vtkSmartPointer<vtkOpenFOAMReader>::New();
  vtkNew<VtkErrorCatcher> errors;
  reader_->AddObserver(vtkCommand::ErrorEvent, errors);
  // The reader takes any file in the case; controlDict is always there, so no
  // dummy .foam file has to be written into someone's case.
  reader_->SetFileName((case_ / "system" / "controlDict").string().c_str());
  // The serial reader reads the reconstructed case (time folders at the top);
  // a decomposed-only case shows up below as "no time directory".
  reader_->SkipZeroTimeOn();
  reader_->CreateCellToPointOn();
  reader_->Use64BitFloatsOn();
  reader_->UpdateInformation();
  if (errors->failed) throw InputError(case_, "vtkOpenFOAMReader cannot read the case: " + errors->message);

  vtkDoubleArray* values = reader_->GetTimeValues();
  vtkStringArray* names = reader_->GetTimeNames();
  std::vector<double> all;
  for (vtkIdType i = 0; values && i < values->GetNumberOfTuples(); ++i) {
    const double t = values->GetValue(i);
    all.push_back(t);
    if (t == 0.0 || !inWindow(t, start, end)) continue;
    times_.push_back(t);
    timeNames_.push_back(names ? names->GetValue(i) : std::to_string(t));
  }
  if (all.empty()) {
    const bool decomposed = fs::exists(case_ / "processor0");
    throw InputError(case_, decomposed ? "no reconstructed time directory (the case is decomposed: run reconstructPar)"
                                       : "no time directory besides 0: the case has not been run");
  }
  if (times_.empty()) {
    std::ostringstream msg;
    msg << "no output time in the window [" << start << ", " << end << "] (time directories span " << all.front()
        << " to " << all.back() << ", time 0 skipped)";
    throw InputError(case_, msg.str());
  }
  for (std::size_t i = 0; i < times_.size(); ++i)
    for (const auto& f : fields_)
      if (!fieldFileExists(case_ / timeNames_[i], f))
        throw InputError(case_ / timeNames_[i] / f, "field file missing (the comparison needs " + f + ")");

  reader_->DisableAllPatchArrays();
  reader_->SetPatchArrayStatus("internalMesh", 1);
  reader_->DisableAllCellArrays();
  for (const auto& f : fields_) reader_->SetCellArrayStatus(f.c_str(), 1);
  reader_->RemoveObserver(errors);
}

VofCase::~VofCase() = default;

void VofCase::load(std::size_t timeIndex) {
  const fs::path where = case_ / timeNames_.at(timeIndex);
  vtkNew<VtkErrorCatcher> errors;
  const unsigned long tag = reader_->AddObserver(vtkCommand::ErrorEvent, errors);
  reader_->UpdateTimeStep(times_[timeIndex]);
  reader_->Update();
  reader_->RemoveObserver(tag);
  if (errors->failed) throw InputError(where, "vtkOpenFOAMReader failed: " + errors->message);

  // Only the internalMesh patch is enabled, so it is block 0.
  vtkMultiBlockDataSet* blocks = reader_->GetOutput();
  mesh_ = blocks && blocks->GetNumberOfBlocks() > 0 ? vtkUnstructuredGrid::SafeDownCast(blocks->GetBlock(0)) : nullptr;
  if (!mesh_ || mesh_->GetNumberOfCells() == 0) throw InputError(where, "the reader returned no internal mesh");
  for (const auto& f : fields_)
    if (!mesh_->GetPointData()->GetArray(f.c_str()))
      throw InputError(where / f, "field could not be read (unreadable file or wrong class)");
  double b[6];
  mesh_->GetBounds(b);
  zMid_ = 0.5 * (b[4] + b[5]);  // the one-cell-thick 2D mesh: sample half way through
}

PointFields VofCase::sample(const std::vector<Point2>& points, const SampleRequest& what) const {
  if (!mesh_) throw std::logic_error("VofCase::sample before load");
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = points.size();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (std::size_t i = 0; i < n; ++i) pts->SetPoint(static_cast<vtkIdType>(i), points[i].x, points[i].y, zMid_);
  vtkNew<vtkPolyData> input;
  input->SetPoints(pts);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(input);
  probe->SetSourceData(mesh_);
  probe->Update();
  vtkDataSet* out = probe->GetOutput();
  vtkPointData* pd = out->GetPointData();
  vtkDataArray* mask = pd->GetArray(probe->GetValidPointMaskArrayName());
  vtkDataArray* alpha = pd->GetArray(kAlpha);
  vtkDataArray* u = what.velocity ? pd->GetArray("U") : nullptr;
  vtkDataArray* p = what.pressure ? pd->GetArray("p") : nullptr;

  PointFields f;
  f.fraction.assign(n, 0.0);
  f.u.assign(n, nan);
  f.v.assign(n, nan);
  f.p.assign(n, nan);
  f.inside.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<vtkIdType>(i);
    if (!mask || mask->GetComponent(id, 0) == 0.0) continue;  // outside the mesh: no water, no values
    f.inside[i] = 1;
    f.fraction[i] = alpha ? alpha->GetComponent(id, 0) : 0.0;
    if (u) {
      f.u[i] = u->GetComponent(id, 0);
      f.v[i] = u->GetComponent(id, 1);
    }
    if (p) f.p[i] = p->GetComponent(id, 0);
  }
  return f;
}

}  // namespace mpsvof
