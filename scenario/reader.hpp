#pragma once
// Reads a TOML scenario and checks it: every key is read through this class, which knows its
// dimension and range; afterwards check_all_used() rejects any key nobody asked for. Every
// error names the file, the key and the value, and says what is allowed.
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sim/types.hpp"
#include "sim/units.hpp"

namespace scenario {

struct Range {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0, 1e300, true, false}; }
  static Range non_negative() { return {0, 1e300, false, false}; }
  static Range unit_interval() { return {0, 1, false, false}; }
};

class ScenarioReader {
 public:
  explicit ScenarioReader(const std::string& path);
  const std::string& path() const { return path_; }
  const std::string& text() const { return text_; }
  bool has(const std::string& key) const;
  // A quantity: a plain number (SI) or a string "<number> <unit>".
  double quantity(const std::string& key, sim::Dim dim, std::optional<double> def, Range r = {});
  double number(const std::string& key, std::optional<double> def, Range r = {});
  int integer(const std::string& key, std::optional<int> def, int lo, int hi);
  std::string choice(const std::string& key, std::optional<std::string> def,
                     const std::vector<std::string>& allowed);
  std::string string(const std::string& key, std::optional<std::string> def);
  bool boolean(const std::string& key, std::optional<bool> def);  // TOML true or false
  std::vector<int> int_list(const std::string& key, std::optional<std::vector<int>> def, int lo, int hi);
  std::vector<double> number_list(const std::string& key);       // required, non-empty
  std::vector<std::string> string_list(const std::string& key);  // required, non-empty
  sim::Vec3 vector3(const std::string& key, sim::Dim dim, std::optional<sim::Vec3> def);
  void check_all_used() const;
  // Replaces whole top-level tables of the scenario with those of a parameter file (e.g.
  // [bond], [contact], [material]); `allowed` lists the tables it may hold. Errors about
  // those keys then name the parameter file.
  void overlay(const std::string& path, const std::vector<std::string>& allowed);
  // overlay() with a parameter file (scenarios/parameters/*.toml): the tables it may hold,
  // [bond], [contact], [material] and [tissue] (`validate --parameters`, `run --parameters`).
  void overlay_parameters(const std::string& path) { overlay(path, {"bond", "contact", "material", "tissue"}); }
  // `key=value` from the command line (`stemcut run --set`): the value as TOML (a number, or a
  // quoted string such as "0.05 ms"; a bare word is taken as a string). It replaces or adds
  // that key; the scenario text records it.
  void set(const std::string& assignment);
  // Whether the two describe the same run: the same document once overlays and sets are applied
  // (keys and values; the text and its comments may differ).
  bool same_document(const ScenarioReader& o) const { return root_ == o.root_; }
  // The document as one canonical text (keys sorted, values only, no comments): what a run's
  // stamp hashes (studies/run_stamp.hpp).
  std::string canonical() const;
  // Files other than scenario and overlays that reading the setup opened (meshes): their
  // contents are part of what a run ran. Noted by whoever opens them.
  void note_file_read(const std::string& path) { files_read_.push_back(path); }
  const std::vector<std::string>& files_read() const { return files_read_; }
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& why) const;

 private:
  toml::node_view<const toml::node> node(const std::string& key) const;
  // Marks the key as read; its node, or an empty view if it is absent and has a default
  // (absent without a default is an error).
  toml::node_view<const toml::node> lookup(const std::string& key, bool has_default);
  double to_si(const std::string& key, const toml::node& n, sim::Dim dim) const;
  void check_range(const std::string& key, const std::string& shown, double v, sim::Dim dim, Range r) const;
  const std::string& source_of(const std::string& key) const;
  std::string path_, text_;
  std::vector<std::pair<std::string, std::string>> overlaid_;  // table, file
  toml::table root_;
  std::vector<std::string> files_read_;
  std::set<std::string> used_;
};

}  // namespace scenario
