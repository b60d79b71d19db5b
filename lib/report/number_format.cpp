#include "lib/report/number_format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace grainproof::report {

std::string fmt(const char* spec, double x) {
  char buf[128];
  std::snprintf(buf, sizeof buf, spec, x);
  return buf;
}

std::string repr(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);  // shortest digits
  const std::string s(buf, res.ptr);
  const std::size_t e = s.find('e');
  std::string mant = s.substr(0, e);
  const int exp10 = std::atoi(s.c_str() + e + 1);
  std::string sign;
  if (mant[0] == '-') sign = "-", mant.erase(0, 1);
  std::string digits;
  for (char c : mant)
    if (c != '.') digits += c;
  if (exp10 < -4 || exp10 >= 16) {  // Python's repr switches to exponent notation here
    std::string out = sign + digits.substr(0, 1) + (digits.size() > 1 ? "." + digits.substr(1) : "");
    char eb[16];
    std::snprintf(eb, sizeof eb, "e%c%02d", exp10 < 0 ? '-' : '+', std::abs(exp10));
    return out + eb;
  }
  if (exp10 < 0) return sign + "0." + std::string(static_cast<std::size_t>(-exp10 - 1), '0') + digits;
  const auto ip = static_cast<std::size_t>(exp10 + 1);
  if (digits.size() <= ip) return sign + digits + std::string(ip - digits.size(), '0') + ".0";
  return sign + digits.substr(0, ip) + "." + digits.substr(ip);
}

std::string percent(double x, int decimals) {
  char spec[16];
  std::snprintf(spec, sizeof spec, "%%+.%df %%%%", decimals);
  return fmt(spec, 100 * x);
}

}  // namespace grainproof::report
