// mpsvof-compare: samples a WC-MPS run and an interFoam case of the same scene
// onto the lines of compare/lines/<scene>.toml, scores them against each other
// and against references, writes CSV + metrics.json and matplotlib plots.
// Exit codes: 0 done, 1 internal error, 2 bad input (file and reason on stderr),
// 3 the outputs are written but the plot script failed.
#include "comparison.hpp"
#include "error.hpp"
#include "plots.hpp"

#include <boost/program_options.hpp>
#include <vtkObject.h>

#include <iostream>

#ifndef MPSVOF_PYTHON  // the build names the interpreter (cmake/WcmpsPython.cmake)
#error "MPSVOF_PYTHON is not defined: build through compare/CMakeLists.txt"
#endif
#ifndef MPSVOF_PLOT_SCRIPT
#define MPSVOF_PLOT_SCRIPT "plot_compare.py"
#endif

namespace po = boost::program_options;

int main(int argc, char** argv) {
  mpsvof::ComparisonOptions o;
  std::string python, script;
  bool noPlots = false, verbose = false;
  po::options_description desc(
      "Usage: mpsvof-compare --lines FILE (--mps RUN | --vof CASE | both) --out DIR [options]\n"
      "Compares a WC-MPS run with an interFoam case on the lines of FILE.\nOptions");
  // clang-format off
  desc.add_options()
    ("help,h", "this help")
    ("lines,l", po::value<std::string>()->required(), "lines file (compare/lines/<scene>.toml)")
    ("mps", po::value<std::string>(), "MPS run folder (holding particles.pvd) or the .pvd itself")
    ("vof", po::value<std::string>(), "interFoam case folder (reconstructed)")
    ("out,o", po::value<std::string>()->required(), "output folder (lines/*.csv, metrics.json, plots/*.png)")
    ("start", po::value<double>(), "window start [s] (overrides [window] start)")
    ("end", po::value<double>(), "window end [s] (overrides [window] end)")
    ("time", po::value<double>(), "one instant: the window [T, T]")
    ("spacing", po::value<double>(), "particle spacing Δl [m] (default: lines file, else inferred from the run)")
    ("kernel-radius", po::value<double>(), "kernel radius r_e / Δl (default: lines file, else 2.1)")
    ("no-plots", po::bool_switch(&noPlots), "write CSV and JSON only")
    ("python", po::value<std::string>(&python)->default_value(MPSVOF_PYTHON), "Python with matplotlib")
    ("plot-script", po::value<std::string>(&script)->default_value(MPSVOF_PLOT_SCRIPT), "plot script")
    ("verbose", po::bool_switch(&verbose), "let VTK print its own warnings too");
  // clang-format on
  po::variables_map vm;
  try {
    po::store(po::parse_command_line(argc, argv, desc), vm);
    if (vm.count("help")) {
      std::cout << desc << '\n';
      return 0;
    }
    po::notify(vm);
    if (vm.count("time") && (vm.count("start") || vm.count("end")))
      throw po::error("--time is one instant; give it or --start/--end, not both");
  } catch (const po::error& e) {
    std::cerr << "mpsvof-compare: " << e.what() << "\n(see --help)\n";
    return 2;
  }
  o.lines = vm["lines"].as<std::string>();
  o.out = vm["out"].as<std::string>();
  if (vm.count("mps")) o.mps = vm["mps"].as<std::string>();
  if (vm.count("vof")) o.vof = vm["vof"].as<std::string>();
  if (vm.count("time")) o.start = o.end = vm["time"].as<double>();
  if (vm.count("start")) o.start = vm["start"].as<double>();
  if (vm.count("end")) o.end = vm["end"].as<double>();
  if (vm.count("spacing")) o.spacing = vm["spacing"].as<double>();
  if (vm.count("kernel-radius")) o.kernelRadius = vm["kernel-radius"].as<double>();
  if (o.spacing && !(*o.spacing > 0.0)) {
    std::cerr << "mpsvof-compare: --spacing must be > 0\n";
    return 2;
  }
  // Our messages name the file and the reason; VTK's own would repeat them less clearly.
  if (!verbose) vtkObject::GlobalWarningDisplayOff();

  try {
    const auto report = mpsvof::runComparison(o);
    std::cout << "mpsvof-compare: " << report.results << " curves from " << report.mpsTimes << " MPS and "
              << report.vofTimes << " VOF output times";
    if (report.spacing) std::cout << " (spacing " << *report.spacing << " m)";
    std::cout << " -> " << o.out.string() << std::endl;  // before the plot script's own output
  } catch (const mpsvof::InputError& e) {
    std::cerr << "mpsvof-compare: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mpsvof-compare: internal error: " << e.what() << '\n';
    return 1;
  }
  if (!noPlots) {
    const int rc = mpsvof::runPlotScript(python, script, o.out);
    if (rc != 0) {
      std::cerr << "mpsvof-compare: plot script " << script << " failed (status " << rc
                << "); CSV and metrics.json are written\n";
      return 3;
    }
  }
  return 0;
}
