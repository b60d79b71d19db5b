// Internal to lib/report/thesis_status*.cpp: what the rules find for one printed entry, and the helpers they share.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace grainproof::report::thesis_detail {

using json = nlohmann::json;

// A printed scalar as a double with one unit of its last printed digit (0 for an exact expression such as
// "10**(-6)" or "4*3*2*2", whose value is exact).
struct Scalar {
  double value = 0, unit = 0;
};
// nullopt for a label, a blank (null) or anything that is not a number.
std::optional<Scalar> printed_scalar(const json& s);
// |ours - printed| <= unit + slack (an exact printed value: within 1e-12 relative plus slack).
bool within_digits(const Scalar& printed, double ours, double slack = 0);
// "1.23457e-05" style, 6 significant digits: the numbers in the reasons.
std::string num(double x);

// A value of ours for one printed scalar (a path: the quantity, with element indices for a matrix: sim/eq156/0/1).
struct Ours {
  double value = 0;
  std::string what;       // what it is: "our simulation (case table7_moving_average, 1584 spheres, moving_average_x_1)"
  std::string why;        // what our value is checked against (the case's reason), may be empty
  bool simulated = true;  // false: the exact theory or a value derived from it
};

// A check of the thesis against itself: `holds` or not, with the sentence that says what was derived.
struct CrossCheck {
  bool holds = true;
  std::string text;
};

struct Context {
  const json& entries;                                    // verify/thesis-printed.json "entries"
  const json& theory;                                     // grainproof theory --json
  const json& results;                                    // grainproof verify --json
  std::map<std::string, Ours> ours;                       // path -> ours (rules add to it)
  std::map<std::size_t, std::vector<CrossCheck>> checks;  // entry index -> cross-checks
  std::map<std::string, std::vector<std::size_t>> by_quantity;

  // The printed scalar of the first entry with this quantity (and element path) printed as a plain decimal, else
  // the first that evaluates; nullopt if none.
  std::optional<Scalar> printed(const std::string& quantity, const std::vector<std::size_t>& element = {}) const;
  // An exact theory value (a {decimal} object or a number) at a path of the theory document; nullopt if none.
  std::optional<double> theory_value(const std::string& path) const;
  void cross_check(const std::string& quantity, CrossCheck c);  // to every entry of the quantity
};

// The simulation values of the results (every check that names a printed value in its `thesis` formula, from a
// case run at the thesis' size) and the named observables the formulas do not cover.
void add_results_ours(Context& cx);
// Values of ours derived from ours (Table 7's error row from our averages, Table 10's decrease, Table 23's maxima)
// and from the exact theory (the normals of Tables 9, 11, 12, the boxes of eq. 143 and sec. 5.2.4).
void add_derived_ours(Context& cx);
// The thesis against its own numbers: an average against its column, a matrix against its symmetric part, the
// solution of eq. 179, proportional matrices, a printed product against its printed result, percentages.
void add_cross_checks(Context& cx);

// A derived value with the uncertainty that the printing of its inputs gives it (one unit of the last digit each, the
// rule of within_digits: rounded or truncated printing; propagated to first order), computed from the inputs by f.
template <class F>
std::pair<double, double> propagate(const std::vector<Scalar>& in, F f) {
  std::vector<double> x;
  for (const auto& s : in) x.push_back(s.value);
  const double v = f(x);
  double u = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i].unit == 0) continue;
    auto y = x;
    y[i] += in[i].unit;
    u += std::abs(f(y) - v);
  }
  return {v, u};
}

// The value at a theory path: a number, or the "decimal" of an exact value; none when the path has neither.
std::optional<double> theory_decimal(const nlohmann::json& theory, const std::string& path);

// The quantity of a printed path with trailing element indices ('sim/eq156/0/1' -> 'sim/eq156', {0, 1}), given the
// printed file's quantities.
std::pair<std::string, std::vector<std::size_t>> split_printed_path(const std::map<std::string, std::vector<std::size_t>>& by_quantity,
                                                                    std::string path);

}  // namespace grainproof::report::thesis_detail
