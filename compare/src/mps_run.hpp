// The MPS side: a run folder (or its particles.pvd), the output times in the
// window, and kernel interpolation at each of them.
#pragma once

#include "kernel_interpolator.hpp"
#include "method.hpp"
#include "particle_set.hpp"
#include "pvd_collection.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace mpsvof {

class MpsRun final : public Method {
 public:
  // `run` is the run folder holding particles.pvd, or the .pvd itself. Throws
  // InputError for a missing run or no output time in [start, end]. Without
  // `spacing`, Δl is the median nearest-neighbour distance of the water particles
  // at the first time in the window.
  MpsRun(const std::filesystem::path& run, double start, double end, bool velocity, bool pressure,
         std::optional<double> spacing, double reOverSpacing);
  ~MpsRun() override;

  [[nodiscard]] std::string label() const override { return "MPS"; }
  [[nodiscard]] std::string source() const override { return pvd_.string(); }
  [[nodiscard]] const std::vector<double>& times() const override { return times_; }
  void load(std::size_t timeIndex) override;
  [[nodiscard]] PointFields sample(const std::vector<Point2>& points, const SampleRequest& what) const override;

  [[nodiscard]] double spacing() const noexcept { return spacing_; }
  [[nodiscard]] bool spacingInferred() const noexcept { return inferred_; }
  [[nodiscard]] double reOverSpacing() const noexcept { return reOverSpacing_; }
  [[nodiscard]] double n0() const { return latticeNumberDensity(reOverSpacing_); }
  [[nodiscard]] const std::filesystem::path& pvd() const noexcept { return pvd_; }
  [[nodiscard]] const std::filesystem::path& fileAt(std::size_t i) const { return files_.at(i); }

 private:
  std::filesystem::path pvd_;
  std::vector<double> times_;
  std::vector<std::filesystem::path> files_;
  bool velocity_, pressure_;
  double spacing_ = 0.0;
  bool inferred_ = false;
  double reOverSpacing_;
  ParticleSet current_;
  std::unique_ptr<KernelInterpolator> interpolator_;
};

}  // namespace mpsvof
