#include "wcmps/io/vtk_output.hpp"

#include "wcmps/io/atomic_file.hpp"

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdio>
#include <sstream>

namespace wcmps {

namespace fs = std::filesystem;

void writeParticlesVtp(const fs::path& file, const ParticleFrame& frame, double time) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkFloatArray> velocity, pressure, density;
  vtkNew<vtkIntArray> kind;
  vtkNew<vtkUnsignedCharArray> surface;
  vtkNew<vtkUnsignedIntArray> id;
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  pressure->SetName("pressure");
  density->SetName("number_density");
  kind->SetName("kind");
  surface->SetName("free_surface");
  id->SetName("id");
  vtkNew<vtkCellArray> vertices;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const vtkIdType k = points->InsertNextPoint(frame.x[i], frame.y[i], 0.0);
    vertices->InsertNextCell(1, &k);
    velocity->InsertNextTuple3(frame.u[i], frame.v[i], 0.0);
    pressure->InsertNextValue(frame.p[i]);
    density->InsertNextValue(frame.n[i]);
    kind->InsertNextValue(static_cast<int>(frame.kind[i]));
    surface->InsertNextValue(frame.surface[i]);
    id->InsertNextValue(frame.id[i]);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(vertices);
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{velocity, pressure, density, kind, surface, id})
    poly->GetPointData()->AddArray(a);
  vtkNew<vtkDoubleArray> timeValue;  // ParaView reads TimeValue from field data
  timeValue->SetName("TimeValue");
  timeValue->InsertNextValue(time);
  poly->GetFieldData()->AddArray(timeValue);

  writeAtomically(file, [&](const fs::path& temporary) {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
      throw OutputError(file.string() + ": VTK could not write the particle file (disk full or not writable?)");
  });
}

void writeParticlesVtp(const fs::path& file, const Particles& ps, double time) {
  writeParticlesVtp(file, frameOf(ps), time);
}

ParticleSeriesWriter::ParticleSeriesWriter(fs::path directory) : directory_(std::move(directory)) {}

fs::path ParticleSeriesWriter::write(const Particles& ps, double time) {
  char name[64];
  std::snprintf(name, sizeof name, "particles_%06zu.vtp", entries_.size());
  const fs::path file = directory_ / name;
  writeParticlesVtp(file, ps, time);
  entries_.emplace_back(time, name);
  writeCollection();
  return file;
}

void ParticleSeriesWriter::writeCollection() const {
  namespace pt = boost::property_tree;
  pt::ptree root;
  pt::ptree& vtkFile = root.add("VTKFile", "");
  vtkFile.put("<xmlattr>.type", "Collection");
  vtkFile.put("<xmlattr>.version", "0.1");
  pt::ptree& collection = vtkFile.add("Collection", "");
  for (const auto& [time, file] : entries_) {
    pt::ptree& dataSet = collection.add("DataSet", "");
    std::ostringstream t;
    t.precision(12);
    t << time;
    dataSet.put("<xmlattr>.timestep", t.str());
    dataSet.put("<xmlattr>.part", "0");
    dataSet.put("<xmlattr>.file", file);
  }
  writeAtomically(directory_ / "particles.pvd", [&](const fs::path& temporary) {
    try {
      pt::write_xml(temporary.string(), root, std::locale(), pt::xml_writer_make_settings<std::string>(' ', 2));
    } catch (const pt::xml_parser_error& e) {
      throw OutputError((directory_ / "particles.pvd").string() + ": " + e.what());
    }
  });
}

}  // namespace wcmps
