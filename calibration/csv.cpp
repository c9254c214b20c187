#include "calibration/csv.hpp"

#include <csv.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/types.hpp"

namespace calibration {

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

namespace {

// What libcsv's callbacks fill: cells of the row being read, finished rows.
struct Reader {
  int line = 0;  // the line being fed
  std::vector<std::string> cells;
  int row_line = 0;
  std::vector<CsvTable::Row> rows;
};

void on_cell(void* s, size_t len, void* data) {
  auto* r = static_cast<Reader*>(data);
  if (r->cells.empty()) r->row_line = r->line;
  r->cells.emplace_back(s ? static_cast<const char*>(s) : "", s ? len : 0);
}

void on_row(int, void* data) {
  auto* r = static_cast<Reader*>(data);
  r->rows.push_back({r->row_line, std::move(r->cells)});
  r->cells.clear();
}

// Whether a line leaves a quoted field open (an odd number of quotes toggles the state).
bool toggles_quote(const std::string& l) {
  size_t q = 0;
  for (char c : l) q += c == '"';
  return q % 2 == 1;
}

}  // namespace

CsvTable parse_csv_table(const std::string& text_in, const std::string& path) {
  std::string text = text_in;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  csv_parser p;
  if (csv_init(&p, CSV_STRICT | CSV_STRICT_FINI) != 0) throw sim::UserError(path + ": cannot start the CSV reader");
  Reader r;
  CsvTable t;
  t.path = path;
  std::istringstream in(text);
  std::string line;
  bool quoted = false;  // inside a quoted field that spans lines
  auto fail = [&](const std::string& what) {
    csv_free(&p);
    throw sim::UserError(path + ":" + std::to_string(r.line) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++r.line;
    if (!quoted) {
      const auto a = line.find_first_not_of(" \t\r");
      if (a != std::string::npos && line[a] == '#') continue;
    }
    if (toggles_quote(line)) quoted = !quoted;
    line += '\n';
    if (csv_parse(&p, line.data(), line.size(), on_cell, on_row, &r) != line.size())
      fail(std::string("not well-formed CSV (") + csv_strerror(csv_error(&p)) +
           "; a quote may only open or close a field, and a quote inside a quoted field is written twice)");
  }
  ++r.line;
  if (csv_fini(&p, on_cell, on_row, &r) != 0) {
    --r.line;
    fail("a quoted field is not closed by the end of the file");
  }
  csv_free(&p);
  if (r.rows.empty()) throw sim::UserError(path + ": empty (no header line)");
  t.header = std::move(r.rows.front().cells);
  t.rows.assign(std::make_move_iterator(r.rows.begin() + 1), std::make_move_iterator(r.rows.end()));
  return t;
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw sim::UserError(path + ": cannot open");
  std::ostringstream s;
  s << f.rdbuf();
  return parse_csv_table(s.str(), path);
}

}  // namespace calibration
