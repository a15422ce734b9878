// A small numeric CSV: '#' comment lines, an optional header row of names, then
// rows of numbers. Used for reference curves and for the bed polyline that
// `wcmps geometry CASE --csv` prints (columns x,y). Not a general CSV reader:
// no quoting, because these files never need it.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mpsvof {

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> header;        // column names; "col1", "col2", ... when the file has none
  std::vector<std::vector<double>> rows;  // every row has header.size() values

  // Index of a named column; throws InputError naming the file and the columns it has.
  [[nodiscard]] std::size_t column(const std::string& name) const;
};

// Throws InputError (file, line number, reason) for a missing file, ragged rows or
// a cell that is not a number.
[[nodiscard]] CsvTable readCsv(const std::filesystem::path& file);

}  // namespace mpsvof
