// A reference curve (experiment, design chart, analytic solution) read from CSV
// and mapped into the scene's units: c = coord_scale * C + coord_offset,
// v = value_scale * V + value_offset. The WES nappe table, for instance, is
// normalised by H_d with the origin at the crest apex; scale = H_d and the
// apex position as offsets put it on the scene's axes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mpsvof {

struct ReferenceSpec {
  std::filesystem::path file;
  std::string quantity;      // which quantity of the line it refers to ("" = the line's only one)
  std::string coordColumn;   // "" = first column
  std::string valueColumn;   // "" = second column
  double coordScale = 1.0, coordOffset = 0.0;
  double valueScale = 1.0, valueOffset = 0.0;
  std::string label;         // legend text; "" = the file name
};

class ReferenceCurve {
 public:
  // Reads and transforms the file; throws InputError for a bad file or column.
  explicit ReferenceCurve(const ReferenceSpec& spec);

  // Linear interpolation in the coordinate; nullopt outside [first, last], so
  // points beyond the reference are simply not compared.
  [[nodiscard]] std::optional<double> at(double coord) const;

  [[nodiscard]] const ReferenceSpec& spec() const noexcept { return spec_; }
  [[nodiscard]] std::string label() const;
  [[nodiscard]] const std::vector<double>& coords() const noexcept { return c_; }
  [[nodiscard]] const std::vector<double>& values() const noexcept { return v_; }

 private:
  ReferenceSpec spec_;
  std::vector<double> c_, v_;  // sorted by coordinate
};

}  // namespace mpsvof
