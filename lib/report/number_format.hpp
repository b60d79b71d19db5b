// Numbers in the study pages, formatted as the studies' Python tools printed them (printf conversions and
// Python's repr, the shortest decimal that reads back to the same double), so the pages keep their bytes.
#pragma once

#include <string>

namespace grainproof::report {

// One printf conversion of one double, e.g. fmt("%+.2e", x).
std::string fmt(const char* spec, double x);
// Python's repr(float): the shortest round-trip digits; fixed notation for 1e-4 <= |x| < 1e16, else d.ddde-XX.
std::string repr(double x);
// 100 x in "%+.2f %" style: fmt_percent(0.0123, 2) = "+1.23 %".
std::string percent(double x, int decimals);

}  // namespace grainproof::report
