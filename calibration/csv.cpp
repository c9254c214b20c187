#include "calibration/csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/types.hpp"

namespace calibration {

namespace {
std::string trim(const std::string& s) {
  const char* blank = " \t\r\n";
  const auto a = s.find_first_not_of(blank);
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(blank) - a + 1);
}
}  // namespace

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && trim(line).back() == ',') out.push_back("");  // a last empty cell
  return out;
}

int CsvTable::column(const std::string& name) const {
  for (size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return static_cast<int>(k);
  return -1;
}

std::size_t CsvTable::require_column(const std::string& name, const std::string& expected) const {
  const int c = column(name);
  if (c < 0) throw sim::UserError(path + ": column '" + name + "' missing (expected columns: " + expected + ")");
  return static_cast<std::size_t>(c);
}

std::string CsvTable::cell(const Row& r, int c) const {
  return c >= 0 && static_cast<size_t>(c) < r.cells.size() ? r.cells[c] : "";
}

double CsvTable::number(const Row& r, int c, bool required) const {
  const std::string s = cell(r, c);
  const std::string where = path + ":" + std::to_string(r.line) + ": column '" + (c >= 0 ? header[c] : "?") + "'";
  if (s.empty()) {
    if (required) throw sim::UserError(where + " is empty (a number is required)");
    return NAN;
  }
  size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v)) throw sim::UserError(where + ": '" + s + "' is not a number");
  return v;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw sim::UserError(path + ": cannot open");
  CsvTable t;
  t.path = path;
  std::string line;
  int n = 0;
  bool have_header = false;
  while (std::getline(f, line)) {
    ++n;
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    if (!have_header) {
      t.header = split_csv(s);
      have_header = true;
    } else {
      t.rows.push_back({n, split_csv(s)});
    }
  }
  if (!have_header) throw sim::UserError(path + ": empty (no header line)");
  return t;
}

}  // namespace calibration
