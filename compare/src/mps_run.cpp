#include "mps_run.hpp"

#include "error.hpp"

#include <cmath>
#include <sstream>

namespace mpsvof {

namespace {
std::filesystem::path findPvd(const std::filesystem::path& run) {
  namespace fs = std::filesystem;
  if (!fs::exists(run)) throw InputError(run, "MPS run not found");
  if (fs::is_directory(run)) {
    const fs::path pvd = run / "particles.pvd";
    if (!fs::is_regular_file(pvd)) throw InputError(pvd, "not found: the MPS run folder has no particle collection");
    return pvd;
  }
  return run;
}
}  // namespace

MpsRun::MpsRun(const std::filesystem::path& run, double start, double end, bool velocity, bool pressure,
               std::optional<double> spacing, double reOverSpacing)
    : pvd_(findPvd(run)), velocity_(velocity), pressure_(pressure), reOverSpacing_(reOverSpacing) {
  const auto entries = readPvd(pvd_);
  for (const auto& e : entries)
    if (inWindow(e.time, start, end)) {
      times_.push_back(e.time);
      files_.push_back(e.file);
    }
  if (times_.empty()) {
    std::ostringstream msg;
    msg << "no output time in the window [" << start << ", " << end << "] (outputs span " << entries.front().time
        << " to " << entries.back().time << ")";
    throw InputError(pvd_, msg.str());
  }
  if (spacing) {
    spacing_ = *spacing;
  } else {
    const ParticleSet first = readParticles(files_.front(), false, false);
    spacing_ = medianNearestNeighbourDistance(first);
    inferred_ = true;
    if (!(spacing_ > 0.0) || !std::isfinite(spacing_))
      throw InputError(files_.front(), "cannot infer the particle spacing (fewer than two distinct water particles); "
                                       "give --spacing");
  }
}

MpsRun::~MpsRun() = default;

void MpsRun::load(std::size_t timeIndex) {
  interpolator_.reset();
  current_ = readParticles(files_.at(timeIndex), velocity_, pressure_);
  interpolator_ = std::make_unique<KernelInterpolator>(current_, spacing_, reOverSpacing_);
}

PointFields MpsRun::sample(const std::vector<Point2>& points, const SampleRequest& what) const {
  if (!interpolator_) throw std::logic_error("MpsRun::sample before load");
  return interpolator_->sample(points, what);
}

}  // namespace mpsvof
