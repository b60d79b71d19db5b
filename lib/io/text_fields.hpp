// Whitespace-separated fields of a text line and strict number parsing, for the LAMMPS readers: a field
// is a number only if all of it parses (no trailing characters).
#pragma once

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace grainproof::io::text {

inline std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  std::string t;
  while (in >> t) v.push_back(t);
  return v;
}

inline bool to_double(const std::string& t, double& x) {
  char* end = nullptr;
  x = std::strtod(t.c_str(), &end);
  return end != t.c_str() && *end == '\0';
}

inline bool to_long(const std::string& t, long& x) {
  char* end = nullptr;
  x = std::strtol(t.c_str(), &end, 10);
  return end != t.c_str() && *end == '\0';
}

}  // namespace grainproof::io::text
