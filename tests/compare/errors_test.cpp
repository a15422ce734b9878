// Bad input: exit code 2, the file and the reason on stderr, no metrics.json.
#include "scenes.hpp"
#include "tool_runner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace fs = std::filesystem;

namespace {
void expectBadInput(const synth::ToolResult& r, const synth::Prepared& p, std::initializer_list<std::string> parts) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  for (const auto& s : parts) EXPECT_NE(r.err.find(s), std::string::npos) << "'" << s << "' not in: " << r.err;
  EXPECT_FALSE(fs::exists(p.out / "metrics.json")) << "outputs written despite the error";
  EXPECT_FALSE(fs::exists(p.out / "lines")) << "outputs written despite the error";
}
}  // namespace

TEST(Errors, MissingRunOrCase) {
  auto p = synth::prepareSmooth("missing");
  const fs::path nowhere = p.dir / "no_such_run";
  auto r = synth::runTool("--lines '" + p.lines.string() + "' --out '" + p.out.string() + "' --mps '" +
                              nowhere.string() + "'",
                          p.dir);
  expectBadInput(r, p, {nowhere.string(), "not found"});
  fs::remove(p.mps / "particles.pvd");
  r = synth::runTool(synth::args(p), p.dir);
  expectBadInput(r, p, {(p.mps / "particles.pvd").string(), "not found"});
  r = synth::runTool("--lines '" + p.lines.string() + "' --out '" + p.out.string() + "' --vof '" + nowhere.string() +
                         "'",
                     p.dir);
  expectBadInput(r, p, {nowhere.string(), "not found"});
}

TEST(Errors, TimeWindowWithNoOutput) {
  const auto p = synth::prepareSmooth("window");
  auto r = synth::runTool(synth::args(p) + " --start 5 --end 6", p.dir);
  expectBadInput(r, p, {(p.mps / "particles.pvd").string(), "no output time in the window [5, 6]"});
  r = synth::runTool(synth::args(p, false, true) + " --start 5 --end 6 --spacing 0.02", p.dir);
  expectBadInput(r, p, {p.vof.string(), "no output time in the window [5, 6]"});
}

TEST(Errors, FieldMissingFromTheData) {
  auto p = synth::prepareSmooth("nofield_mps", {.pressure = false});
  auto r = synth::runTool(synth::args(p, true, false), p.dir);
  expectBadInput(r, p, {"particles_000000.vtp", "'pressure' missing"});

  p = synth::prepareSmooth("nofield_vof", {}, {.timesWithoutAlpha = {0.2}});
  r = synth::runTool(synth::args(p, false, true) + " --spacing 0.02", p.dir);
  expectBadInput(r, p, {(p.vof / "0.2" / "alpha.water").string(), "missing"});
}

TEST(Errors, TruncatedParticleFile) {
  auto p = synth::prepareSmooth("truncated_mps");
  const fs::path vtp = p.mps / "particles_000000.vtp";
  std::ifstream in(vtp, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  synth::writeText(vtp, text.substr(0, text.size() / 2));  // a run killed while writing
  const auto r = synth::runTool(synth::args(p, true, false), p.dir);
  expectBadInput(r, p, {"particles_000000.vtp", "truncated or corrupt"});
}

TEST(Errors, LineOutsideTheDomain) {
  const auto p = synth::prepareSmooth("outside");
  synth::writeText(p.lines, "[window]\nstart = 0.1\nend = 0.3\n"
                            "[[profile]]\nname = \"far\"\nstart = [5.0, 0.1]\nend = [5.0, 0.3]\n");
  auto r = synth::runTool(synth::args(p, true, false), p.dir);
  expectBadInput(r, p, {p.lines.string(), "line 'far'", "outside the MPS domain"});
  r = synth::runTool(synth::args(p, false, true), p.dir);
  expectBadInput(r, p, {p.lines.string(), "line 'far'", "outside the VOF domain"});
}

TEST(Errors, BadCommandLine) {
  const auto p = synth::prepareSmooth("cli");
  auto r = synth::runTool("--out '" + p.out.string() + "'", p.dir);
  expectBadInput(r, p, {"lines"});
  r = synth::runTool("--lines '" + p.lines.string() + "' --out '" + p.out.string() + "'", p.dir);
  expectBadInput(r, p, {"nothing to compare"});
  r = synth::runTool(synth::args(p) + " --time 0.1 --start 0", p.dir);
  expectBadInput(r, p, {"--time"});
}
