#pragma once
// Plain CSV files (no quoting: the tables of this project and the measured data a user hands
// over): one line split at commas, and a whole table with its header. Both accept what
// spreadsheets write: Windows line endings (CR LF) and spaces around the cells.
#include <cstddef>
#include <string>
#include <vector>

namespace calibration {

// The cells of one line, each without surrounding blanks or a trailing carriage return.
std::vector<std::string> split_csv(const std::string& line);

// A table: the header's names, and each data row with its line number in the file (for the
// error messages). Blank lines and lines starting with '#' (comments, provenance) are skipped.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  struct Row {
    int line = 0;
    std::vector<std::string> cells;
  };
  std::vector<Row> rows;
  // The column's index, or -1 when the header lacks it.
  int column(const std::string& name) const;
  // The column's index; a UserError naming the file and the columns it must have when missing.
  std::size_t require_column(const std::string& name, const std::string& expected) const;
  // A cell as text ("" when the row is short).
  std::string cell(const Row& r, int column) const;
  // A cell as a number: a UserError naming file, line and column when it is not one, or when
  // it is empty and `required`; NaN when empty and not required.
  double number(const Row& r, int column, bool required) const;
};
// Reads `path`; a UserError when it cannot be opened or has no header.
CsvTable read_csv_table(const std::string& path);

}  // namespace calibration
