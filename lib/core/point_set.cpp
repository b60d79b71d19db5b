#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "lib/core/point_set.hpp"

namespace grainproof::core {

namespace {
[[noreturn]] void fail(const std::string& text, const std::string& rule) {
  throw std::invalid_argument("selection \"" + text + "\": " + rule);
}
}  // namespace

Selection Selection::parse(const std::string& text) {
  Selection s;
  if (text == "all") return s;
  const auto colon = text.find(':');
  if (colon == std::string::npos) fail(text, "expected \"all\", \"center:N\" or \"box:x0,x1,y0,y1,z0,z1\"");
  const std::string kind = text.substr(0, colon), args = text.substr(colon + 1);
  if (kind == "centre") fail(text, "write \"center:N\" (one spelling, as the thesis writes it)");
  if (kind == "center") {
    if (args.empty() || args.find_first_not_of("0123456789") != std::string::npos)
      fail(text, "the count \"" + args + "\" must be a positive integer");
    errno = 0;
    const unsigned long long n = std::strtoull(args.c_str(), nullptr, 10);
    if (errno != 0 || n == 0) fail(text, "the count \"" + args + "\" must be a positive integer");
    s.kind = Kind::center;
    s.center_count = static_cast<std::size_t>(n);
    return s;
  }
  if (kind == "box") {
    std::vector<double> v;
    std::size_t pos = 0;
    while (true) {
      const auto comma = args.find(',', pos);
      const std::string item = args.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || errno != 0 || !std::isfinite(x))
        fail(text, "box bound \"" + item + "\" is not a finite number");
      v.push_back(x);
      if (comma == std::string::npos) break;
      pos = comma + 1;
    }
    if (v.size() != 6) fail(text, "a box needs 6 numbers x0,x1,y0,y1,z0,z1, got " + std::to_string(v.size()));
    static const char* axis[3] = {"x", "y", "z"};
    for (std::size_t k = 0; k < 3; ++k)
      if (!(v[2 * k] < v[2 * k + 1]))
        fail(text,
             std::string(axis[k]) + "0 = " + std::to_string(v[2 * k]) + " must be < " + axis[k] + "1 = " + std::to_string(v[2 * k + 1]));
    s.kind = Kind::box;
    for (std::size_t k = 0; k < 6; ++k) s.box[k] = v[k];
    return s;
  }
  fail(text, "unknown kind \"" + kind + "\" (expected all, center or box)");
}

}  // namespace grainproof::core
