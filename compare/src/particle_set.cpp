#include "particle_set.hpp"

#include "error.hpp"
#include "vtk_errors.hpp"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <fstream>
#include <string>

#include <cmath>

namespace mpsvof {

namespace {
vtkDataArray* requireArray(vtkPolyData* data, const char* name, int components, const std::filesystem::path& vtp) {
  vtkDataArray* a = data->GetPointData()->GetArray(name);
  if (!a) throw InputError(vtp, std::string("point array '") + name + "' missing");
  if (a->GetNumberOfComponents() < components)
    throw InputError(vtp, std::string("point array '") + name + "' has " +
                              std::to_string(a->GetNumberOfComponents()) + " components, needs " +
                              std::to_string(components));
  return a;
}
bool endsWithClosingTag(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 64);
  std::string end(static_cast<std::size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(end.data(), tail);
  const auto last = end.find_last_not_of(" \t\r\n");
  const std::string tag = "</VTKFile>";
  return in && last != std::string::npos && last + 1 >= tag.size() && end.compare(last + 1 - tag.size(), tag.size(), tag) == 0;
}
}  // namespace

ParticleSet readParticles(const std::filesystem::path& vtp, bool velocity, bool pressure) {
  if (!std::filesystem::is_regular_file(vtp)) throw InputError(vtp, "particle file listed in the collection not found");
  // A file cut short (a run killed while writing, a full disk) can parse without an
  // error from VTK, missing its last arrays: a complete one ends with </VTKFile>.
  if (!endsWithClosingTag(vtp)) throw InputError(vtp, "truncated or corrupt: it does not end with </VTKFile>");
  vtkNew<vtkXMLPolyDataReader> reader;
  vtkNew<VtkErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(vtp.string().c_str());
  reader->Update();
  vtkPolyData* data = reader->GetOutput();
  if (errors->failed || !data || reader->GetErrorCode() != 0)
    throw InputError(vtp, "not a readable VTK XML PolyData file (truncated or corrupt?)" +
                              (errors->message.empty() ? "" : ": " + errors->message));
  vtkDataArray* kind = requireArray(data, "kind", 1, vtp);
  vtkDataArray* vel = velocity ? requireArray(data, "velocity", 2, vtp) : nullptr;
  vtkDataArray* p = pressure ? requireArray(data, "pressure", 1, vtp) : nullptr;

  ParticleSet set;
  const vtkIdType n = data->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i) {
    const double k = kind->GetComponent(i, 0);
    if (!(k == 0.0 || k == 1.0 || k == 2.0 || k == 3.0)) continue;  // storage or unknown: no physics
    double x[3];
    data->GetPoint(i, x);
    set.position.push_back({x[0], x[1]});
    set.kind.push_back(static_cast<ParticleKind>(static_cast<int>(k)));
    if (vel) {
      set.u.push_back(vel->GetComponent(i, 0));
      set.v.push_back(vel->GetComponent(i, 1));
    }
    if (p) set.pressure.push_back(p->GetComponent(i, 0));
  }
  if (set.size() == 0) throw InputError(vtp, "no fluid, wall, dummy or buffer particles in the file");
  return set;
}

}  // namespace mpsvof
