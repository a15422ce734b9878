// Results regression of the time step: short, coarse runs compared field by field
// (positions, velocities, pressures, matched by particle id) against reference files
// in tests/wcmps/data/, and bit-identity of two runs at the same thread count.
//
// The references pin the numbers the step produces, so that a speed change that
// alters the results beyond round-off shows up here. A change of the physics on
// purpose (a new operator, kernel, EOS, boundary treatment) changes them: regenerate
// the references deliberately, after the physics tests pass, with
//
//   WCMPS_UPDATE_REFERENCE=1 build/tests/wcmps_tests --gtest_filter='Regression.*'
//
// which rewrites tests/wcmps/data/*.csv in the source tree (commit them with the
// change and say why in the commit message).
//
// Tolerance: the step's sums may be reordered or fused (cell order, fused sweeps,
// x^7 by multiplication), which changes the last bits; over a few hundred steps of a
// coarse dam break these differences stay below about 1e-11 m in position, 1e-9 m/s
// in velocity and 1e-6 Pa in pressure (measured). The tolerances below are about
// 100 times those, and far below what a change of the physics gives (changing r_e,
// the EOS exponent or the gradient form moves positions by 1e-6 m and pressures by
// 1 Pa or more within these runs).
#include "test_support.hpp"
#include "wcmps/case/scene_builder.hpp"
#include "wcmps/solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace wcmps;

namespace {

struct Row {
  int kind = 0;
  double x = 0, y = 0, u = 0, v = 0, p = 0;
};

struct Tolerance {
  double position = 1e-9;   // m
  double velocity = 1e-7;   // m/s
  double pressure = 1e-4;   // Pa, plus the relative part
  double pressureRelative = 1e-9;
};

// Runs `steps` steps of a case on `threads` OpenMP threads; the particles at the end.
Particles runSteps(const std::string& caseFile, const std::vector<std::string>& overrides, int steps, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const CaseConfig c = loadCase(test::sourcePath(caseFile), overrides);
  Solver solver(c, buildParticles(c));
  for (int s = 0; s < steps; ++s) {
    const auto bad = solver.step();
    EXPECT_FALSE(bad.has_value()) << caseFile << ": unstable at step " << s << ": " << (bad ? bad->reason : "");
    if (bad) break;
  }
  omp_set_num_threads(before);
  return solver.particles();
}

// Fluid, wall and inflow particles by id (dummy particles never move and carry no
// pressure; storage particles carry nothing).
std::map<std::uint32_t, Row> rowsOf(const Particles& ps) {
  std::map<std::uint32_t, Row> rows;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Kind k = ps.kind[i];
    if (k == Kind::Dummy || k == Kind::Storage) continue;
    rows[ps.id[i]] = Row{static_cast<int>(k), ps.x[i], ps.y[i], ps.u[i], ps.v[i], ps.p[i]};
  }
  return rows;
}

std::string referencePath(const std::string& name) { return test::sourcePath("tests/wcmps/data/" + name + ".csv"); }

void writeReference(const std::string& name, const std::string& what, const std::map<std::uint32_t, Row>& rows) {
  std::ofstream out(referencePath(name));
  out << "# " << what << "\n# regenerate: WCMPS_UPDATE_REFERENCE=1 build/tests/wcmps_tests --gtest_filter='Regression.*'\n";
  out << "id,kind,x,y,u,v,p\n";
  char line[256];
  for (const auto& [id, r] : rows) {
    std::snprintf(line, sizeof line, "%u,%d,%.12g,%.12g,%.12g,%.12g,%.12g\n", id, r.kind, r.x, r.y, r.u, r.v, r.p);
    out << line;
  }
  ASSERT_TRUE(out.good()) << "cannot write " << referencePath(name);
}

std::map<std::uint32_t, Row> readReference(const std::string& name) {
  std::ifstream in(referencePath(name));
  std::map<std::uint32_t, Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'i') continue;
    Row r;
    unsigned id = 0;
    if (std::sscanf(line.c_str(), "%u,%d,%lf,%lf,%lf,%lf,%lf", &id, &r.kind, &r.x, &r.y, &r.u, &r.v, &r.p) == 7) rows[id] = r;
  }
  return rows;
}

// Compares a run against its reference (or rewrites the reference when asked to).
void checkAgainstReference(const std::string& name, const std::string& what, const Particles& ps, const Tolerance& tol) {
  const auto rows = rowsOf(ps);
  if (const char* update = std::getenv("WCMPS_UPDATE_REFERENCE"); update && std::string(update) == "1") {
    writeReference(name, what, rows);
    GTEST_SKIP() << "reference " << referencePath(name) << " rewritten";
  }
  const auto reference = readReference(name);
  ASSERT_FALSE(reference.empty()) << "no reference " << referencePath(name);
  ASSERT_EQ(rows.size(), reference.size()) << "particle count differs from the reference";
  double dPos = 0, dVel = 0, dP = 0;
  int bad = 0;
  for (const auto& [id, ref] : reference) {
    const auto it = rows.find(id);
    ASSERT_NE(it, rows.end()) << "particle " << id << " missing";
    const Row& r = it->second;
    EXPECT_EQ(r.kind, ref.kind) << "particle " << id;
    const double ep = std::hypot(r.x - ref.x, r.y - ref.y), ev = std::hypot(r.u - ref.u, r.v - ref.v),
                 eP = std::abs(r.p - ref.p);
    dPos = std::max(dPos, ep), dVel = std::max(dVel, ev), dP = std::max(dP, eP);
    if (!(ep <= tol.position && ev <= tol.velocity && eP <= tol.pressure + tol.pressureRelative * std::abs(ref.p))) {
      if (++bad <= 5)
        ADD_FAILURE() << "particle " << id << ": position off by " << ep << " m, velocity by " << ev << " m/s, pressure by "
                      << eP << " Pa (reference p = " << ref.p << ")";
    }
  }
  EXPECT_EQ(bad, 0) << bad << " particles outside the tolerance";
  std::printf("[ %s ] largest differences: position %.3g m, velocity %.3g m/s, pressure %.3g Pa\n", name.c_str(), dPos,
              dVel, dP);
}

bool bitIdentical(const Particles& a, const Particles& b) {
  auto same = [](const auto& x, const auto& y) {
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), [](auto p, auto q) {
             return std::memcmp(&p, &q, sizeof p) == 0;
           });
  };
  return same(a.x, b.x) && same(a.y, b.y) && same(a.u, b.u) && same(a.v, b.v) && same(a.p, b.p) && same(a.n, b.n) &&
         same(a.id, b.id) && same(a.kind, b.kind) && same(a.surface, b.surface);
}

// The paper's scheme (walls on the bed line, EOS wall pressure): its references were
// written before the scheme became a preset, so these tests also pin that the preset
// reproduces it.
const std::vector<std::string> kDamBreak{"particles.spacing=0.05", "mps.scheme=\"paper\""};
// The summation scheme (walls at the geometry, the conservative gradient), the project's
// default before the generalized scheme; its references keep their names ("_default").
const std::vector<std::string> kDamBreakSummation{"particles.spacing=0.05", "mps.scheme=\"summation\""};
// The default scheme, generalized.
const std::vector<std::string> kDamBreakGeneralized{"particles.spacing=0.05"};

}  // namespace

// Dam break at dl = 0.05 m (800 fluid particles), 500 steps, default gradient form.
TEST(Regression, DamBreakMatchesReference) {
  const Particles ps = runSteps("mpsCases/damBreak.toml", kDamBreak, 500, 2);
  checkAgainstReference("dam_break_dl005_500", "mpsCases/damBreak.toml, particles.spacing=0.05, scheme paper, 500 steps", ps,
                        Tolerance{});
}

TEST(Regression, DamBreakSummationSchemeMatchesReference) {
  const Particles ps = runSteps("mpsCases/damBreak.toml", kDamBreakSummation, 500, 2);
  checkAgainstReference("dam_break_dl005_500_default", "mpsCases/damBreak.toml, particles.spacing=0.05, scheme summation, 500 steps",
                        ps, Tolerance{});
}

TEST(Regression, DamBreakDefaultSchemeMatchesReference) {
  const Particles ps = runSteps("mpsCases/damBreak.toml", kDamBreakGeneralized, 500, 2);
  checkAgainstReference("dam_break_dl005_500_generalized",
                        "mpsCases/damBreak.toml, particles.spacing=0.05, the default scheme (generalized), 500 steps", ps,
                        Tolerance{});
}

// The other two pressure-gradient forms, 200 steps each.
TEST(Regression, DamBreakMinimumAndDifferenceFormsMatchReference) {
  for (const char* form : {"min", "difference"}) {
    auto overrides = kDamBreak;
    overrides.push_back(std::string("mps.pressure_gradient=\"") + form + "\"");
    const Particles ps = runSteps("mpsCases/damBreak.toml", overrides, 200, 2);
    checkAgainstReference(std::string("dam_break_dl005_200_") + form,
                          std::string("mpsCases/damBreak.toml, particles.spacing=0.05, pressure_gradient=") + form + ", 200 steps",
                          ps, Tolerance{});
  }
}

// Open channel: inflow buffer (storage particles taken), free outflow, the wall law.
TEST(Regression, ChannelWithWallLawMatchesReference) {
  const Particles ps =
      runSteps("mpsCases/channel.toml", {"particles.spacing=0.02", "turbulence.wall_law=true", "mps.scheme=\"paper\""}, 500, 2);
  checkAgainstReference("channel_dl002_walllaw_500", "mpsCases/channel.toml, particles.spacing=0.02, wall_law, scheme paper, 500 steps",
                        ps, Tolerance{});
  const Particles geo =
      runSteps("mpsCases/channel.toml", {"particles.spacing=0.02", "turbulence.wall_law=true", "mps.scheme=\"summation\""}, 500, 2);
  checkAgainstReference("channel_dl002_walllaw_500_default",
                        "mpsCases/channel.toml, particles.spacing=0.02, wall_law, scheme summation, 500 steps", geo, Tolerance{});
}

// Same thread count, same bits: two runs of the dam break on 2 threads.
TEST(Regression, BitIdenticalAtTheSameThreadCount) {
  const Particles a = runSteps("mpsCases/damBreak.toml", kDamBreak, 120, 2);
  const Particles b = runSteps("mpsCases/damBreak.toml", kDamBreak, 120, 2);
  EXPECT_TRUE(bitIdentical(a, b)) << "two runs on 2 threads differ";
  const Particles c = runSteps("mpsCases/damBreak.toml", kDamBreak, 120, 1);
  const Particles d = runSteps("mpsCases/damBreak.toml", kDamBreak, 120, 1);
  EXPECT_TRUE(bitIdentical(c, d)) << "two runs on 1 thread differ";
}
