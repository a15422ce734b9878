#include "wcmps/io/progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace wcmps {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}

void ProgressLine::update(const Solver& s, double endTime, double wall) {
  if (!enabled_ || wall - last_ < 0.5) return;
  last_ = wall;
  const double rate = static_cast<double>(s.steps()) / wall;
  const double eta = s.time() > 0.0 ? wall * (endTime - s.time()) / s.time() : 0.0;
  std::fprintf(stderr, "\r  t = %.4f / %.4f s  dt = %.3e  %.0f steps/s  ETA %.0f s   ", s.time(), endTime, s.dt(), rate, eta);
}

void ProgressLine::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace wcmps
