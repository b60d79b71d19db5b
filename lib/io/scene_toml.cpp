// The scene parser's TOML helpers (scene_toml.hpp).
#include "lib/io/scene_toml.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "lib/io/scene.hpp"

namespace grainproof::io::scene_detail {

// Valid keys per table; "" is the top level. Order = documentation order.
const std::map<std::string, std::vector<std::string>>& schema() {
  static const std::map<std::string, std::vector<std::string>> s = {
      {"", {"description", "packing", "material", "run", "initial", "relax", "load", "output"}},
      {"packing",
       {"dimension", "lattice", "boundary", "n", "p", "q", "radius", "overlap", "count", "radii", "fractions", "volume_fraction", "seed",
        "file", "format", "max_initial_overlap"}},
      {"material", {"density", "stiffness", "dashpot", "background_damping"}},
      {"run", {"duration", "dt", "precision", "skin", "gravity", "remap"}},
      {"initial", {"random_velocity", "seed", "velocity"}},
      {"relax", {"kinetic_energy_below", "time_limit", "check_every"}},
      {"load", {"boundary", "amplitude", "period", "start"}},
      {"output", {"every", "observables", "files", "digits", "name", "vtk_strain", "vtk_strain_reference"}},
  };
  return s;
}

std::string show(const toml::node& n) {
  std::ostringstream os;
  os.precision(17);
  if (auto s = n.as_string())
    os << '"' << s->get() << '"';
  else if (auto d = n.as_floating_point())
    os << d->get();
  else if (auto i = n.as_integer())
    os << i->get();
  else if (auto b = n.as_boolean())
    os << (b->get() ? "true" : "false");
  else if (auto a = n.as_array())
    os << toml::toml_formatter{*a};
  else if (auto t = n.as_table())
    os << toml::toml_formatter{*t};
  else
    os << "<value>";
  return os.str();
}

std::string nearest(const std::string& key, const std::vector<std::string>& options) {
  std::string best;
  std::size_t bd = std::string::npos;
  for (const auto& o : options) {
    const std::size_t d = edit_distance(key, o);
    if (d < bd) bd = d, best = o;
  }
  return best;
}

void check_keys(const Ctx& cx, const toml::table& t, const std::string& table) {
  const auto& valid = schema().at(table);
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    const std::string full = table.empty() ? key : table + "." + key;
    const std::string sug = nearest(key, valid);
    cx.fail(full, v, "unknown key; did you mean " + (table.empty() ? sug : table + "." + sug) + "?");
  }
}

double get_number(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, bool required, double fallback) {
  const toml::node* n = t.get(key);
  const std::string full = table + "." + key;
  if (!n) {
    if (required) cx.fail(full, "", "missing (required)");
    return fallback;
  }
  if (auto d = n->as_floating_point()) return d->get();
  if (auto i = n->as_integer()) return static_cast<double>(i->get());
  cx.fail(full, *n, "must be a number");
}

double positive(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, bool required, double fallback,
                bool allow_zero) {
  const double x = get_number(cx, t, table, key, required, fallback);
  if (t.get(key) && !(allow_zero ? x >= 0 : x > 0)) cx.fail(table + "." + key, *t.get(key), allow_zero ? "must be >= 0" : "must be > 0");
  if (t.get(key) && !std::isfinite(x)) cx.fail(table + "." + key, *t.get(key), "must be finite");
  return x;
}

long get_int(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, bool required, long fallback) {
  const toml::node* n = t.get(key);
  const std::string full = table + "." + key;
  if (!n) {
    if (required) cx.fail(full, "", "missing (required)");
    return fallback;
  }
  if (auto i = n->as_integer()) return static_cast<long>(i->get());
  cx.fail(full, *n, "must be an integer");
}

std::string get_string(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key,
                       const std::vector<std::string>& allowed, const std::string& fallback) {
  const toml::node* n = t.get(key);
  const std::string full = table + "." + key;
  if (!n) return fallback;
  auto s = n->as_string();
  if (!s) cx.fail(full, *n, "must be a string");
  const std::string v = s->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
    cx.fail(full, *n, "must be one of " + list + "; did you mean \"" + nearest(v, allowed) + "\"?");
  }
  return v;
}

std::vector<std::string> get_list(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key,
                                  const std::vector<std::string>& allowed) {
  std::vector<std::string> out;
  const toml::node* n = t.get(key);
  const std::string full = table + "." + key;
  if (!n) return out;
  auto arr = n->as_array();
  if (!arr) cx.fail(full, *n, "must be an array of strings");
  for (const auto& e : *arr) {
    auto s = e.as_string();
    if (!s) cx.fail(full, e, "must be an array of strings");
    const std::string v = s->get();
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
      cx.fail(full, e, "each entry must be one of " + list + "; did you mean \"" + nearest(v, allowed) + "\"?");
    }
    if (std::find(out.begin(), out.end(), v) != out.end()) cx.fail(full, e, "listed twice");
    out.push_back(v);
  }
  return out;
}

std::array<double, 3> get_vec3(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key) {
  std::array<double, 3> v{0, 0, 0};
  const toml::node* n = t.get(key);
  if (!n) return v;
  auto arr = n->as_array();
  if (!arr || arr->size() != 3) cx.fail(table + "." + key, *n, "must be an array of three numbers [x, y, z]");
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& e = *arr->get(k);
    if (auto d = e.as_floating_point())
      v[k] = d->get();
    else if (auto i = e.as_integer())
      v[k] = static_cast<double>(i->get());
    else
      cx.fail(table + "." + key, *n, "must be an array of three numbers [x, y, z]");
  }
  return v;
}

const toml::table* sub(const Ctx& cx, const toml::table& root, const std::string& name, bool required) {
  const toml::node* n = root.get(name);
  if (!n) {
    if (required) cx.fail("[" + name + "]", "", "missing table (required)");
    return nullptr;
  }
  auto t = n->as_table();
  if (!t) cx.fail(name, *n, "must be a table [" + name + "]");
  check_keys(cx, *t, name);
  return t;
}

// Deterministic uniform numbers in [-1, 1) (splitmix64): the same initial state on every platform.
double uniform_pm1(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-52 - 1.0;
}

toml::table parse_toml(std::string_view text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": TOML syntax error: " << e.description();
    throw std::invalid_argument(os.str());
  }
}

std::vector<double> get_numbers(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key) {
  std::vector<double> v;
  const toml::node* n = t.get(key);
  if (!n) return v;
  auto arr = n->as_array();
  if (!arr || arr->empty()) cx.fail(table + "." + key, *n, "must be an array of numbers");
  for (const auto& e : *arr) {
    if (auto d = e.as_floating_point())
      v.push_back(d->get());
    else if (auto i = e.as_integer())
      v.push_back(static_cast<double>(i->get()));
    else
      cx.fail(table + "." + key, *n, "must be an array of numbers");
  }
  return v;
}

// Keys that `what` does not take: the first one present is an error naming the conflict.
void refuse(const Ctx& cx, const toml::table& pk, std::initializer_list<const char*> keys, const std::string& why) {
  for (const char* k : keys)
    if (const toml::node* n = pk.get(k)) cx.fail(std::string("packing.") + k, *n, why);
}

}  // namespace grainproof::io::scene_detail
