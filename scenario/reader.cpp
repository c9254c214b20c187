#include "scenario/reader.hpp"

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

namespace scenario {

ScenarioReader::ScenarioReader(const std::string& path) : path_(path) {
  std::ifstream f(path);
  if (!f) throw sim::UserError(path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << f.rdbuf();
  text_ = ss.str();
  try {
    root_ = toml::parse(text_, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw sim::UserError(m.str());
  }
}

const std::string& ScenarioReader::source_of(const std::string& key) const {
  for (const auto& [table, file] : overlaid_)
    if (key == table || key.rfind(table + ".", 0) == 0) return file;
  return path_;
}

void ScenarioReader::overlay(const std::string& path, const std::vector<std::string>& allowed) {
  std::ifstream f(path);
  if (!f) throw sim::UserError(path + ": cannot open the parameter file");
  std::stringstream ss;
  ss << f.rdbuf();
  toml::table params;
  try {
    params = toml::parse(ss.str(), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << path << ":" << e.source().begin.line << ":" << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw sim::UserError(m.str());
  }
  for (const auto& [k, v] : params) {
    const std::string key(k.str());
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("[" + a + "]");
    if (!ok || !v.is_table())
      throw sim::UserError(path + ": table '" + key + "': a parameter file holds only the tables " + list);
    root_.insert_or_assign(key, *v.as_table());
    overlaid_.emplace_back(key, path);
  }
  text_ += "\n# ---- parameters from " + path + " (they replace the tables above of the same name)\n" + ss.str();
}

void ScenarioReader::set(const std::string& a) {
  const auto eq = a.find('=');
  auto trim = [](std::string t) {
    const auto b = t.find_first_not_of(" \t"), e = t.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
  };
  const std::string key = eq == std::string::npos ? "" : trim(a.substr(0, eq));
  const std::string value = eq == std::string::npos ? "" : trim(a.substr(eq + 1));
  if (key.empty() || value.empty() || key.find_first_of(" \t\"'[]") != std::string::npos)
    throw sim::UserError("--set '" + a + "': expected key=value, e.g. coupling.bullet_step='\"0.05 ms\"' or cutting.radial_angle=\"10 deg\"");
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::parse("v = \"" + value + "\"");  // a bare word: a string
  }
  // walk the dotted key, making tables as needed
  toml::table* t = &root_;
  std::string rest = key;
  for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
    const std::string head = rest.substr(0, dot);
    rest = rest.substr(dot + 1);
    auto* node = t->get(head);
    if (!node) t = t->insert_or_assign(head, toml::table{}).first->second.as_table();
    else if (node->is_table()) t = node->as_table();
    else throw sim::UserError("--set " + key + ": '" + head + "' is a value in " + path_ + ", not a table");
  }
  t->insert_or_assign(rest, *parsed.get("v"));
  text_ += "\n# ---- set on the command line: " + key + " = " + value + "\n";
}

void ScenarioReader::fail(const std::string& key, const std::string& value, const std::string& why) const {
  throw sim::UserError(source_of(key) + ": key '" + key + "'" + (value.empty() ? "" : " = " + value) + ": " + why);
}

toml::node_view<const toml::node> ScenarioReader::node(const std::string& key) const {
  return toml::node_view<const toml::node>(root_.at_path(key).node());
}

toml::node_view<const toml::node> ScenarioReader::lookup(const std::string& key, bool has_default) {
  used_.insert(key);
  auto n = node(key);
  if (!n && !has_default) fail(key, "", "missing (required)");
  return n;
}

std::string ScenarioReader::canonical() const {
  std::ostringstream o;
  o << root_;
  return o.str();
}

bool ScenarioReader::has(const std::string& key) const { return root_.at_path(key).node() != nullptr; }

static std::string show(const toml::node& n) {
  std::ostringstream s;
  n.visit([&](auto&& v) { s << v; });
  return s.str();
}

double ScenarioReader::to_si(const std::string& key, const toml::node& n, sim::Dim dim) const {
  if (auto i = n.as_integer()) return static_cast<double>(i->get());
  if (auto d = n.as_floating_point()) return d->get();
  if (auto s = n.as_string()) {
    try {
      return sim::parse_quantity(s->get(), dim);
    } catch (const std::invalid_argument& e) {
      fail(key, show(n), e.what());
    }
  }
  fail(key, show(n), std::string("expected a number or a string \"<number> <unit>\" (SI unit: ") +
                         (*sim::si_unit(dim) ? sim::si_unit(dim) : "none") + ")");
}

void ScenarioReader::check_range(const std::string& key, const std::string& shown, double v, sim::Dim dim,
                                 Range r) const {
  const bool ok = (r.lo_open ? v > r.lo : v >= r.lo) && (r.hi_open ? v < r.hi : v <= r.hi) && std::isfinite(v);
  if (ok) return;
  std::ostringstream m;
  const std::string u = *sim::si_unit(dim) ? std::string(" ") + sim::si_unit(dim) : "";
  m << "out of range: must be ";
  if (r.lo > -1e300) m << (r.lo_open ? "> " : ">= ") << r.lo << u;
  if (r.lo > -1e300 && r.hi < 1e300) m << " and ";
  if (r.hi < 1e300) m << (r.hi_open ? "< " : "<= ") << r.hi << u;
  fail(key, shown, m.str());
}

double ScenarioReader::quantity(const std::string& key, sim::Dim dim, std::optional<double> def, Range r) {
  auto n = lookup(key, def.has_value());
  if (!n) return *def;
  const double v = to_si(key, *n.node(), dim);
  check_range(key, show(*n.node()), v, dim, r);
  return v;
}

double ScenarioReader::number(const std::string& key, std::optional<double> def, Range r) {
  return quantity(key, sim::Dim::dimensionless, def, r);
}

int ScenarioReader::integer(const std::string& key, std::optional<int> def, int lo, int hi) {
  auto n = lookup(key, def.has_value());
  if (!n) return *def;
  auto i = n.as_integer();
  if (!i) fail(key, show(*n.node()), "expected an integer");
  const long long v = i->get();
  if (v < lo || v > hi) fail(key, show(*n.node()), "out of range: must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(v);
}

std::string ScenarioReader::string(const std::string& key, std::optional<std::string> def) {
  auto n = lookup(key, def.has_value());
  if (!n) return *def;
  auto s = n.as_string();
  if (!s) fail(key, show(*n.node()), "expected a string");
  return s->get();
}

bool ScenarioReader::boolean(const std::string& key, std::optional<bool> def) {
  auto n = lookup(key, def.has_value());
  if (!n) return *def;
  auto b = n.as_boolean();
  if (!b) fail(key, show(*n.node()), "expected true or false");
  return b->get();
}

std::string ScenarioReader::choice(const std::string& key, std::optional<std::string> def,
                                   const std::vector<std::string>& allowed) {
  const std::string v = string(key, def);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(key, "\"" + v + "\"", "not one of the allowed values: " + list);
}

std::vector<int> ScenarioReader::int_list(const std::string& key, std::optional<std::vector<int>> def, int lo, int hi) {
  auto n = lookup(key, def.has_value());
  if (!n) return *def;
  auto arr = n.as_array();
  if (!arr || arr->empty()) fail(key, show(*n.node()), "expected a non-empty array of integers");
  std::vector<int> out;
  for (const auto& e : *arr) {
    auto i = e.as_integer();
    if (!i || i->get() < lo || i->get() > hi)
      fail(key, show(*n.node()), "each entry must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
    out.push_back(static_cast<int>(i->get()));
  }
  return out;
}

std::vector<double> ScenarioReader::number_list(const std::string& key) {
  auto n = lookup(key, false);
  auto arr = n.as_array();
  if (!arr || arr->empty()) fail(key, show(*n.node()), "expected a non-empty array of numbers");
  std::vector<double> out;
  for (const auto& e : *arr) {
    const auto v = e.value<double>();
    if (!v || !std::isfinite(*v)) fail(key, show(*n.node()), "each entry must be a number");
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> ScenarioReader::string_list(const std::string& key) {
  auto n = lookup(key, false);
  auto arr = n.as_array();
  if (!arr || arr->empty()) fail(key, show(*n.node()), "expected a non-empty array of strings");
  std::vector<std::string> out;
  for (const auto& e : *arr) {
    const auto v = e.value<std::string>();
    if (!v) fail(key, show(*n.node()), "each entry must be a string");
    out.push_back(*v);
  }
  return out;
}

sim::Vec3 ScenarioReader::vector3(const std::string& key, sim::Dim dim, std::optional<sim::Vec3> def) {
  auto n = lookup(key, def.has_value());
  if (!n) return *def;
  auto arr = n.as_array();
  if (!arr || arr->size() != 3) fail(key, show(*n.node()), "expected an array of 3 values");
  sim::Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = to_si(key, *arr->get(k), dim);
  return v;
}

void ScenarioReader::check_all_used() const {
  // Walk every leaf key; one that no reader asked for is a typo or an unsupported option.
  std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& t, const std::string& prefix) {
    for (const auto& [k, v] : t) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (auto sub = v.as_table()) {
        walk(*sub, key);
        continue;
      }
      if (!used_.count(key)) {
        std::string known;
        const std::string parent = prefix;
        for (const auto& u : used_) {
          const auto dot = u.find_last_of('.');
          const std::string up = dot == std::string::npos ? "" : u.substr(0, dot);
          if (up == parent) known += (known.empty() ? "" : ", ") + u.substr(dot == std::string::npos ? 0 : dot + 1);
        }
        fail(key, show(v), "unknown key" + (known.empty() ? std::string(" (this table takes no keys)")
                                                           : " (known keys here: " + known + ")"));
      }
    }
  };
  walk(root_, "");
}

}  // namespace scenario
