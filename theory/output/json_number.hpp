// JSON form of exact numbers: {"exact": "<canonical radical form>", "value": <double>, "decimal": "<30 digits>"}.
#pragma once

#include <nlohmann/json.hpp>

#include "lib/math/vec.hpp"
#include "theory/exact/q23.hpp"

namespace grainproof::theory {

inline constexpr int json_decimal_digits = 30;

inline nlohmann::json to_json_number(const exact::Q23& x) {
  return {{"exact", x.str()}, {"value", x.to_double()}, {"decimal", x.decimal(json_decimal_digits)}};
}
inline nlohmann::json to_json_number(const exact::PiTimes& x) {
  return {{"exact", x.str()}, {"value", x.to_double()}, {"decimal", x.decimal(json_decimal_digits)}};
}
inline nlohmann::json to_json_number(const math::Vec3<exact::Q23>& v) {
  return nlohmann::json::array({to_json_number(v[0]), to_json_number(v[1]), to_json_number(v[2])});
}
template <std::size_t R, std::size_t C>
nlohmann::json to_json_number(const math::Mat<exact::Q23, R, C>& m) {
  auto out = nlohmann::json::array();
  for (std::size_t i = 0; i < R; ++i) {
    auto row = nlohmann::json::array();
    for (std::size_t j = 0; j < C; ++j) row.push_back(to_json_number(m(i, j)));
    out.push_back(row);
  }
  return out;
}
template <class Range>
nlohmann::json to_json_list(const Range& r) {
  auto out = nlohmann::json::array();
  for (const auto& x : r) out.push_back(to_json_number(x));
  return out;
}

}  // namespace grainproof::theory
