#pragma once
// One line of a plain CSV file (no quoting: the tables of this project) split at commas.
#include <sstream>
#include <string>
#include <vector>

namespace calibration {

inline std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

}  // namespace calibration
