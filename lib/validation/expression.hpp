// The formulas of a validation case (verify/cases/*.toml): a reference such as
//   theory('energy_density_coefficient') * k * delta^2 / l^3
// or a thesis value such as printed('wall_fit_eq142/slope') + printed('wall_fit_eq142/intercept') / N,
// evaluated in the scalar type of the run (double, quad, mpfr50), so that a quad case can be compared
// at 1e-25 and not at the 1e-16 of a formula evaluated in double.
//
// Grammar: expr := term (('+'|'-') term)*; term := unary (('*'|'/') unary)*; unary := '-' unary | power;
// power := primary ('^' unary)?; primary := number | name | name '(' 'quoted path' ')' | '(' expr ')'.
// A name is a run variable (Variables); a call names a lookup (theory, printed) that returns the value
// as a decimal string, which is read at the precision of T. "{row}" inside a quoted path is replaced by
// the integer variable row before the lookup. Errors name the formula, the position and what was expected.
#pragma once

#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace grainproof::validation {

// A decimal string read at the precision of T (double: correctly rounded by strtod).
template <class T>
T from_decimal(const std::string& text) {
  if constexpr (std::is_same_v<T, double>) {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size()) throw std::invalid_argument("not a decimal number: " + text);
    return v;
  } else {
    return T(text);
  }
}

// Looks up a quoted path for a function name ("theory", "printed") and returns a decimal string.
using Lookup = std::function<std::string(const std::string& function, const std::string& path)>;

template <class T>
class Formula {
 public:
  Formula(std::string_view text, const std::map<std::string, T>& vars, Lookup lookup) : s_(text), vars_(vars), lookup_(std::move(lookup)) {}

  T evaluate() {
    pos_ = 0;
    T v = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("formula \"" + std::string(s_) + "\" at " + std::to_string(pos_) + ": " + what);
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  T expr() {
    T v = term();
    for (;;) {
      if (eat('+'))
        v = v + term();
      else if (eat('-'))
        v = v - term();
      else
        return v;
    }
  }
  T term() {
    T v = unary();
    for (;;) {
      if (eat('*'))
        v = v * unary();
      else if (eat('/'))
        v = v / unary();
      else
        return v;
    }
  }
  T unary() {
    if (eat('-')) return -unary();
    return power();
  }
  T power() {
    T b = primary();
    if (eat('^')) {
      const std::size_t at = pos_;
      T e = unary();
      const double ed = static_cast<double>(e);
      if (ed != std::round(ed) || std::abs(ed) > 64) {
        pos_ = at;
        fail("an exponent must be a small integer");
      }
      T r(1);
      for (int i = 0; i < std::abs(static_cast<int>(ed)); ++i) r = r * b;
      return ed < 0 ? T(T(1) / r) : r;
    }
    return b;
  }
  T primary() {
    skip();
    if (pos_ >= s_.size()) fail("expected a number, a name or '('");
    if (eat('(')) {
      T v = expr();
      if (!eat(')')) fail("expected ')'");
      return v;
    }
    const char c = s_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '.')) ++pos_;
      if (pos_ < s_.size() && (s_[pos_] == 'e' || s_[pos_] == 'E')) {
        ++pos_;
        if (pos_ < s_.size() && (s_[pos_] == '+' || s_[pos_] == '-')) ++pos_;
        while (pos_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[pos_]))) ++pos_;
      }
      return from_decimal<T>(std::string(s_.substr(start, pos_ - start)));  // read at the precision of T
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = pos_;
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
      const std::string name(s_.substr(start, pos_ - start));
      if (eat('(')) {
        skip();
        if (!eat('\'')) fail("expected a quoted path after " + name + "(");
        const std::size_t ps = pos_;
        while (pos_ < s_.size() && s_[pos_] != '\'') ++pos_;
        if (pos_ >= s_.size()) fail("unterminated quoted path");
        std::string path(s_.substr(ps, pos_ - ps));
        ++pos_;
        if (!eat(')')) fail("expected ')'");
        return from_decimal<T>(lookup_(name, interpolate(path)));
      }
      auto it = vars_.find(name);
      if (it == vars_.end()) {
        pos_ = start;
        std::string known;
        for (const auto& [k, v] : vars_) known += (known.empty() ? "" : ", ") + k;
        fail("unknown variable '" + name + "' (known: " + known + ")");
      }
      return it->second;
    }
    fail("expected a number, a name or '('");
  }
  std::string interpolate(std::string path) const {
    for (std::size_t b; (b = path.find('{')) != std::string::npos;) {
      const std::size_t e = path.find('}', b);
      if (e == std::string::npos) fail("unterminated '{' in path " + path);
      const std::string var = path.substr(b + 1, e - b - 1);
      auto it = vars_.find(var);
      if (it == vars_.end()) fail("unknown variable '{" + var + "}' in path " + path);
      path.replace(b, e - b + 1, std::to_string(static_cast<long long>(std::llround(static_cast<double>(it->second)))));
    }
    return path;
  }

  std::string_view s_;
  const std::map<std::string, T>& vars_;
  Lookup lookup_;
  std::size_t pos_ = 0;
};

}  // namespace grainproof::validation
