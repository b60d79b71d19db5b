// The TOML helpers of the scene parser (lib/io/scene.cpp): typed getters that check each value and fail with
// "<file>: <key> = <value>: <rule>", the key schema and the "did you mean" suggestion. Internal to lib/io (not
// installed): no other module includes it.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace grainproof::io::scene_detail {

inline const std::vector<std::string> kObservables = {"energy", "stress", "contacts", "positions", "wall_forces", "box"};
inline const std::vector<std::string> kFiles = {"ene", "fstat", "data", "vtk"};
inline constexpr double kMaxSpheres = 2e7;  // ~1 GB of packing alone; beyond that use LAMMPS (grainproof export lammps)

// A TOML value as the messages show it.
std::string show(const toml::node& n);

struct Ctx {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& rule) const {
    throw std::invalid_argument(file + ": " + key + (value.empty() ? "" : " = " + value) + ": " + rule);
  }
  [[noreturn]] void fail(const std::string& key, const toml::node& n, const std::string& rule) const { fail(key, show(n), rule); }
};

const std::map<std::string, std::vector<std::string>>& schema();
std::string nearest(const std::string& key, const std::vector<std::string>& options);
void check_keys(const Ctx& cx, const toml::table& t, const std::string& table);
double get_number(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, bool required, double fallback);
double positive(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, bool required, double fallback,
                bool allow_zero);
long get_int(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key, bool required, long fallback);
std::string get_string(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key,
                       const std::vector<std::string>& allowed, const std::string& fallback);
std::vector<std::string> get_list(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key,
                                  const std::vector<std::string>& allowed);
std::array<double, 3> get_vec3(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key);
const toml::table* sub(const Ctx& cx, const toml::table& root, const std::string& name, bool required);
double uniform_pm1(std::uint64_t& state);
toml::table parse_toml(std::string_view text, const std::string& name);
std::vector<double> get_numbers(const Ctx& cx, const toml::table& t, const std::string& table, const std::string& key);
void refuse(const Ctx& cx, const toml::table& pk, std::initializer_list<const char*> keys, const std::string& why);

}  // namespace grainproof::io::scene_detail
