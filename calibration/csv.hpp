#pragma once
// The one CSV reader of the project (every table it reads: the reference tables, the measured
// data of the gap diagnosis, design and factor tables, the runs' own summary.csv, curve.csv and
// validation.csv). RFC 4180 through libcsv (Debian's libcsv-dev), with what spreadsheets write:
// Windows or Unix line endings, a UTF-8 byte-order mark, quoted fields (commas, quotes and line
// breaks inside them), blanks around unquoted cells, blank lines anywhere. Lines whose first
// character outside a quoted field is '#' are comments (provenance notes, a run's status line).
#include <cstddef>
#include <string>
#include <vector>

namespace calibration {

// A table: the header's names, and each data row with its line number in the file (for the
// error messages).
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  struct Row {
    int line = 0;  // 1-based line of the file where the row's first cell ends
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
// Reads `path`; a UserError when it cannot be opened, is not well-formed CSV (naming the line),
// or has no header.
CsvTable read_csv_table(const std::string& path);
// The same from text in memory (`path` names it in the messages).
CsvTable parse_csv_table(const std::string& text, const std::string& path);

}  // namespace calibration
