// The particle series as ParaView reads it: each .vtp holds every particle but the storage
// ones, with the arrays vtk_output.hpp names; particles.pvd lists the frames with their times.
#include "test_support.hpp"
#include "wcmps/io/vtk_output.hpp"

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <string>

using namespace wcmps;

namespace {

Particles sample() {
  Particles ps;
  ps.add(Kind::Fluid, Vec2(0.1, 0.2), Vec2(1.5, -0.5));
  ps.add(Kind::Wall, Vec2(0.0, 0.0));
  ps.add(Kind::Storage, Vec2(9.0, 9.0));
  ps.add(Kind::Dummy, Vec2(0.0, -0.01));
  ps.add(Kind::InflowBuffer, Vec2(-0.1, 0.2), Vec2(0.3, 0.0));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.p[i] = 100.0 * static_cast<double>(i);
    ps.n[i] = 10.0 + static_cast<double>(i);
    ps.id[i] = static_cast<std::uint32_t>(40 + i);
  }
  ps.surface[0] = 1;
  return ps;
}

vtkSmartPointer<vtkPolyData> read(const std::filesystem::path& file) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(file.string().c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

}  // namespace

TEST(VtkOutput, FrameHoldsEveryParticleButStorageWithItsArrays) {
  const auto dir = test::scratchDir("vtk-output-frame");
  std::filesystem::create_directories(dir);
  const Particles ps = sample();
  writeParticlesVtp(dir / "frame.vtp", ps, 0.25);
  const auto poly = read(dir / "frame.vtp");
  ASSERT_EQ(poly->GetNumberOfPoints(), 4) << "storage particles are never written";
  vtkPointData* pd = poly->GetPointData();
  for (const char* name : {"velocity", "pressure", "number_density", "kind", "free_surface", "id"})
    ASSERT_NE(pd->GetArray(name), nullptr) << name;
  EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
  // The fluid particle, first in and first out.
  double xyz[3];
  poly->GetPoint(0, xyz);
  EXPECT_DOUBLE_EQ(xyz[0], 0.1);
  EXPECT_DOUBLE_EQ(xyz[1], 0.2);
  EXPECT_DOUBLE_EQ(pd->GetArray("velocity")->GetComponent(0, 0), 1.5);
  EXPECT_DOUBLE_EQ(pd->GetArray("velocity")->GetComponent(0, 1), -0.5);
  EXPECT_DOUBLE_EQ(pd->GetArray("pressure")->GetTuple1(0), 0.0);
  EXPECT_DOUBLE_EQ(pd->GetArray("free_surface")->GetTuple1(0), 1.0);
  EXPECT_DOUBLE_EQ(pd->GetArray("id")->GetTuple1(0), 40.0);
  // The kinds as the header numbers them, the storage particle left out.
  int kinds[4];
  for (int i = 0; i < 4; ++i) kinds[i] = static_cast<int>(pd->GetArray("kind")->GetTuple1(i));
  EXPECT_EQ(kinds[0], 0);
  EXPECT_EQ(kinds[1], 1);
  EXPECT_EQ(kinds[2], 2);
  EXPECT_EQ(kinds[3], 3);
  EXPECT_DOUBLE_EQ(pd->GetArray("pressure")->GetTuple1(2), 300.0) << "the dummy particle, after the storage one";
}

TEST(VtkOutput, SeriesListsEachFrameWithItsTime) {
  const auto dir = test::scratchDir("vtk-output-series");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ParticleSeriesWriter series(dir);
  const Particles ps = sample();
  const auto first = series.write(ps, 0.0);
  const auto second = series.write(ps, 0.125);
  EXPECT_EQ(series.count(), 2u);
  EXPECT_TRUE(std::filesystem::exists(first));
  EXPECT_TRUE(std::filesystem::exists(second));
  EXPECT_NE(first, second);
  const std::string pvd = test::readFile(dir / "particles.pvd");
  EXPECT_NE(pvd.find(first.filename().string()), std::string::npos) << pvd;
  EXPECT_NE(pvd.find(second.filename().string()), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("0.125"), std::string::npos) << pvd;
  EXPECT_EQ(read(second)->GetNumberOfPoints(), 4);
}
