#include "synthetic.hpp"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace synth {

void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

fs::path freshDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = info ? std::string(info->test_suite_name()) + "." + info->name() : std::string("x");
  std::replace(tag.begin(), tag.end(), '/', '_');
  const fs::path dir = fs::path(MPSVOF_TEST_BINARY_DIR) / "work" / tag / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void writeCsv(const fs::path& file, const std::string& header, const std::vector<std::pair<double, double>>& rows) {
  std::ostringstream os;
  os << "# synthetic reference written by the test\n" << header << '\n';
  char buf[64];
  for (const auto& [a, b] : rows) {
    std::snprintf(buf, sizeof buf, "%.12g,%.12g\n", a, b);
    os << buf;
  }
  writeText(file, os.str());
}

// ---- MPS ------------------------------------------------------------------

namespace {

struct Particle {
  double x, y;
  int kind;
};

std::vector<Particle> lattice(const Scene& s, double t) {
  std::vector<Particle> out;
  const double d = s.spacing;
  const int nx = static_cast<int>(std::lround(s.lx / d));
  for (int i = 0; i < nx; ++i) {
    const double x = (i + 0.5) * d;
    if (s.wallRows) {
      out.push_back({x, -0.5 * d, 1});
      out.push_back({x, -1.5 * d, 2});
      out.push_back({x, -2.5 * d, 2});
    }
    if (s.front && x >= s.front(t)) continue;
    for (int j = 0;; ++j) {
      const double y = (j + 0.5) * d;
      if (y >= s.surface(x, t)) break;
      out.push_back({x, y, 0});
    }
  }
  return out;
}

}  // namespace

void writeMpsRun(const fs::path& dir, const Scene& s, const std::vector<double>& times, MpsOptions o) {
  fs::create_directories(dir);
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    const auto parts = lattice(s, t);
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToDouble();
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkDoubleArray> vel, pres, nd;
    vtkNew<vtkIntArray> kind, fs;
    vel->SetName("velocity");
    vel->SetNumberOfComponents(3);
    pres->SetName("pressure");
    nd->SetName("number_density");
    kind->SetName("kind");
    fs->SetName("free_surface");
    for (const auto& p : parts) {
      const vtkIdType id = pts->InsertNextPoint(p.x, p.y, 0.0);
      verts->InsertNextCell(1, &id);
      const bool water = p.kind == 0;
      vel->InsertNextTuple3(water ? s.u(p.x, p.y, t) : 0.0, water ? s.v(p.x, p.y, t) : 0.0, 0.0);
      // Wall particles carry the pressure of the fluid above them (method §4); dummies none.
      pres->InsertNextValue(p.kind == 2 ? 0.0 : s.p(p.x, p.y, t));
      nd->InsertNextValue(0.0);
      kind->InsertNextValue(p.kind);
      fs->InsertNextValue(0);
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetVerts(verts);
    poly->GetPointData()->AddArray(vel);
    if (o.pressure) poly->GetPointData()->AddArray(pres);
    poly->GetPointData()->AddArray(nd);
    poly->GetPointData()->AddArray(kind);
    poly->GetPointData()->AddArray(fs);
    char name[64];
    std::snprintf(name, sizeof name, "particles_%06zu.vtp", k);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName((dir / name).string().c_str());
    writer->SetInputData(poly);
    if (writer->Write() != 1) throw std::runtime_error("cannot write " + (dir / name).string());
    pvd << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\"" << name << "\"/>\n";
  }
  pvd << "  </Collection>\n</VTKFile>\n";
  writeText(dir / "particles.pvd", pvd.str());
}

// ---- OpenFOAM -------------------------------------------------------------

namespace {

std::string header(const char* cls, const std::string& location, const char* object) {
  std::ostringstream os;
  os << "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class " << cls << ";\n    location \"" << location
     << "\";\n    object " << object << ";\n}\n";
  return os.str();
}

std::string timeName(double t) {
  std::ostringstream os;
  os << t;  // like OpenFOAM's "general" time format for these values
  return os.str();
}

// Volume fraction of water in the cell [x0, x0+h] x [y0, y0+h]: the surface is
// taken as flat across the cell at its centre value, the front as vertical.
double cellAlpha(const Scene& s, double x0, double y0, double hx, double hy, double t) {
  const double xc = x0 + 0.5 * hx;
  double a = std::clamp((s.surface(xc, t) - y0) / hy, 0.0, 1.0);
  if (s.front) a *= std::clamp((s.front(t) - x0) / hx, 0.0, 1.0);
  return a;
}

}  // namespace

void writeFoamCase(const fs::path& dir, const Scene& s, const std::vector<double>& times, FoamOptions o) {
  fs::create_directories(dir / "system");
  fs::create_directories(dir / "constant");
  const double dz = 0.1 * std::min(s.lx / s.nx, s.ly / s.ny);
  writeText(dir / "system" / "controlDict",
            header("dictionary", "system", "controlDict") +
                "application interFoam;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\nendTime 1;\n"
                "deltaT 0.01;\nwriteControl adjustableRunTime;\nwriteInterval 0.1;\nwriteFormat ascii;\n"
                "writePrecision 10;\ntimeFormat general;\ntimePrecision 6;\n");
  std::ostringstream bm;
  bm << header("dictionary", "system", "blockMeshDict") << "convertToMeters 1;\nvertices\n(\n"
     << "    (0 0 0) (" << s.lx << " 0 0) (" << s.lx << " " << s.ly << " 0) (0 " << s.ly << " 0)\n"
     << "    (0 0 " << dz << ") (" << s.lx << " 0 " << dz << ") (" << s.lx << " " << s.ly << " " << dz << ") (0 "
     << s.ly << " " << dz << ")\n);\n"
     << "blocks ( hex (0 1 2 3 4 5 6 7) (" << s.nx << " " << s.ny << " 1) simpleGrading (1 1 1) );\n"
     << "boundary\n(\n"
     << "    bed { type wall; faces ( (1 5 4 0) ); }\n"
     << "    sides { type wall; faces ( (0 4 7 3) (2 6 5 1) ); }\n"
     << "    atmosphere { type patch; faces ( (3 7 6 2) ); }\n"
     << "    frontAndBack { type empty; faces ( (0 3 2 1) (4 5 6 7) ); }\n);\n";
  writeText(dir / "system" / "blockMeshDict", bm.str());
  const std::string cmd = "cd '" + dir.string() + "' && WM_PROJECT_DIR=/usr/share/openfoam " MPSVOF_BLOCKMESH +
                          std::string(" > log.blockMesh 2>&1");
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("blockMesh failed in " + dir.string());

  const double hx = s.lx / s.nx, hy = s.ly / s.ny;
  auto write = [&](const std::string& tn, double t, bool junk, bool alpha) {
    // blockMesh numbers the cells of one block x fastest, then y.
    std::ostringstream U, P, A;
    const int n = s.nx * s.ny;
    U << header("volVectorField", tn, "U") << "dimensions [0 1 -1 0 0 0 0];\ninternalField nonuniform List<vector> "
      << n << "\n(\n";
    P << header("volScalarField", tn, "p") << "dimensions [1 -1 -2 0 0 0 0];\ninternalField nonuniform List<scalar> "
      << n << "\n(\n";
    A << header("volScalarField", tn, "alpha.water")
      << "dimensions [0 0 0 0 0 0 0];\ninternalField nonuniform List<scalar> " << n << "\n(\n";
    char buf[128];
    for (int j = 0; j < s.ny; ++j)
      for (int i = 0; i < s.nx; ++i) {
        const double xc = (i + 0.5) * hx, yc = (j + 0.5) * hy;
        const double a = junk ? 0.0 : cellAlpha(s, i * hx, j * hy, hx, hy, t);
        std::snprintf(buf, sizeof buf, "(%.12g %.12g 0)\n", junk ? 100.0 : s.u(xc, yc, t), junk ? 100.0 : s.v(xc, yc, t));
        U << buf;
        std::snprintf(buf, sizeof buf, "%.12g\n", junk ? 1e6 : s.p(xc, yc, t));
        P << buf;
        std::snprintf(buf, sizeof buf, "%.12g\n", a);
        A << buf;
      }
    // On the bed, values as interFoam writes them for a calculated p and as a
    // slip-free synthetic U: the analytic values at the face centres.
    std::ostringstream bedU, bedP;
    bedU << "nonuniform List<vector> " << s.nx << "\n(\n";
    bedP << "nonuniform List<scalar> " << s.nx << "\n(\n";
    for (int i = 0; i < s.nx; ++i) {
      const double xf = (i + 0.5) * hx;
      std::snprintf(buf, sizeof buf, "(%.12g %.12g 0)\n", junk ? 100.0 : s.u(xf, 0.0, t), junk ? 100.0 : s.v(xf, 0.0, t));
      bedU << buf;
      std::snprintf(buf, sizeof buf, "%.12g\n", junk ? 1e6 : s.p(xf, 0.0, t));
      bedP << buf;
    }
    bedU << ")";
    bedP << ")";
    const std::string rest = "    sides { type zeroGradient; }\n    atmosphere { type zeroGradient; }\n"
                             "    frontAndBack { type empty; }\n}\n";
    U << ");\nboundaryField\n{\n    bed { type fixedValue; value " << bedU.str() << "; }\n" << rest;
    P << ");\nboundaryField\n{\n    bed { type calculated; value " << bedP.str() << "; }\n" << rest;
    A << ");\nboundaryField\n{\n    bed { type zeroGradient; }\n" << rest;
    writeText(dir / tn / "U", U.str());
    writeText(dir / tn / "p", P.str());
    if (alpha) writeText(dir / tn / "alpha.water", A.str());
  };
  write("0", 0.0, true, true);  // initial condition: junk that must be skipped
  for (double t : times) {
    const bool alpha = std::find(o.timesWithoutAlpha.begin(), o.timesWithoutAlpha.end(), t) == o.timesWithoutAlpha.end();
    write(timeName(t), t, false, alpha);
  }
}

}  // namespace synth
